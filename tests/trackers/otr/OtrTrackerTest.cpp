// The tracker on synthetic RGB-D sequences of a moving textured square.
#include "OtrTracker.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "SyntheticImages.h"
#include "TrackDiagnostics.h"

namespace rgbdbench::otr {
namespace {

using testing::Diagnostic;
using testing::MakeFrame;
using testing::RandomMap;
using testing::RenderSquare;
using testing::Scene;

double Iou(const RgbdbenchBox& a, const RgbdbenchBox& b) {
    const double x1 = std::max(a.x, b.x), y1 = std::max(a.y, b.y);
    const double x2 = std::min(a.x + a.w, b.x + b.w), y2 = std::min(a.y + a.h, b.y + b.h);
    const double inter = std::max(0.0, x2 - x1) * std::max(0.0, y2 - y1);
    return inter / (a.w * a.h + b.w * b.h - inter);
}

// The repository's table read from its file (the defaults use the same table, built in).
std::string ParametersWithTable() {
    return "{\"color_names_path\": \"" + std::string(RGBDBENCH_DATA_DIR) +
           "/colornames/w2crs.txt\"}";
}

const cv::Size kSize(320, 240);
constexpr int kSide = 48;

// Top-left of the square at frame i: a smooth path across the image.
cv::Point2d Path(int i) { return {60 + 2.5 * i, 70 + 30 * std::sin(i * 0.08)}; }

TEST(OtrTracker, TracksAMovingSquare) {
    OtrTracker tracker(ParametersWithTable());
    Scene s = RenderSquare(kSize, Path(0).x, Path(0).y, kSide, true);
    tracker.Init(MakeFrame(s.rgb, s.depth, 0), RgbdbenchBox{Path(0).x, Path(0).y, kSide, kSide});
    double min_iou = 1.0;
    for (int i = 1; i < 60; ++i) {
        s = RenderSquare(kSize, Path(i).x, Path(i).y, kSide, true);
        const TrackResult r = tracker.Update(MakeFrame(s.rgb, s.depth, i));
        ASSERT_TRUE(r.present) << "frame " << i;
        // 6 of the 2D tracker, 9 of the pre-image, 3 of the snapshots, the verdict's rule.
        ASSERT_EQ(r.diagnostics.size(), 19u);
        EXPECT_EQ(r.diagnostics[0].first, "peak_response");
        EXPECT_EQ(r.diagnostics[5].first, "learning");
        EXPECT_EQ(r.diagnostics[9].first, "icp_model_coverage");
        EXPECT_EQ(r.diagnostics[14].first, "preimage_restarted");
        EXPECT_EQ(r.diagnostics[14].second, 0.0) << "a model that fits is not restarted";
        EXPECT_EQ(r.diagnostics[15].first, "snapshot_count");
        EXPECT_EQ(r.diagnostics[16].first, "redetecting");
        EXPECT_EQ(r.diagnostics[17].first, "snapshot_adopted");
        EXPECT_EQ(r.diagnostics[18].first, "verdict_rule");
        EXPECT_EQ(r.diagnostics[18].second, static_cast<double>(VerdictRule::kTracked));
        min_iou = std::min(min_iou, Iou(r.box, RgbdbenchBox{Path(i).x, Path(i).y, kSide, kSide}));
    }
    EXPECT_GT(min_iou, 0.7);
}

TEST(OtrTracker, FollowsAScaleChange) {
    OtrTracker tracker("{}");  // HOG + gray only
    const cv::Point2d c(160, 120);
    auto box = [&](double side) {
        return RgbdbenchBox{c.x - side / 2, c.y - side / 2, side, side};
    };
    Scene s = RenderSquare(kSize, c.x - 30, c.y - 30, 60, true);
    tracker.Init(MakeFrame(s.rgb, s.depth, 0), box(60));
    double side = 60;
    TrackResult r;
    for (int i = 1; i <= 25; ++i) {
        side *= 1.01;
        const int is = static_cast<int>(std::lround(side));
        s = RenderSquare(kSize, c.x - is / 2.0, c.y - is / 2.0, is, true);
        r = tracker.Update(MakeFrame(s.rgb, s.depth, i));
        ASSERT_TRUE(r.present) << "frame " << i;
    }
    EXPECT_NEAR(r.box.w / side, 1.0, 0.08);
}

TEST(OtrTracker, TheAuthorsBoxLagsTheScaleByOneFrame) {
    // box_previous_scale changes only what is reported: frame t's box has the size that ours
    // reports at frame t - 1, around frame t's centre.
    OtrTracker ours("{}"), theirs(R"({"box_previous_scale": true})");
    const cv::Point2d c(160, 120);
    const RgbdbenchBox first{c.x - 30, c.y - 30, 60, 60};
    Scene s = RenderSquare(kSize, c.x - 30, c.y - 30, 60, true);
    ours.Init(MakeFrame(s.rgb, s.depth, 0), first);
    theirs.Init(MakeFrame(s.rgb, s.depth, 0), first);
    RgbdbenchBox previous = first;
    double side = 60;
    bool grew = false;
    for (int i = 1; i <= 20; ++i) {
        side *= 1.02;
        const int is = static_cast<int>(std::lround(side));
        s = RenderSquare(kSize, c.x - is / 2.0, c.y - is / 2.0, is, true);
        const TrackResult a = ours.Update(MakeFrame(s.rgb, s.depth, i));
        const TrackResult b = theirs.Update(MakeFrame(s.rgb, s.depth, i));
        ASSERT_TRUE(a.present && b.present) << "frame " << i;
        EXPECT_DOUBLE_EQ(b.box.w, previous.w) << "frame " << i;
        EXPECT_DOUBLE_EQ(b.box.h, previous.h) << "frame " << i;
        EXPECT_DOUBLE_EQ(b.box.x + b.box.w / 2, a.box.x + a.box.w / 2) << "frame " << i;
        EXPECT_DOUBLE_EQ(b.box.y + b.box.h / 2, a.box.y + a.box.h / 2) << "frame " << i;
        grew = grew || a.box.w > previous.w;
        previous = a.box;
    }
    EXPECT_TRUE(grew) << "the scale never changed, so the test shows nothing";
}

// Starts tracker on the square at `at` and tracks it jittering by a pixel or two in place
// for frames - 1 updates; returns the next frame index.
int TrackAJitteringSquare(OtrTracker& tracker, cv::Size size, cv::Point2d at, int frames) {
    Scene s = RenderSquare(size, at.x, at.y, kSide, true);
    tracker.Init(MakeFrame(s.rgb, s.depth, 0), RgbdbenchBox{at.x, at.y, kSide, kSide});
    int frame = 1;
    for (; frame < frames; ++frame) {
        s = RenderSquare(size, at.x + (frame % 3), at.y, kSide, true);
        EXPECT_TRUE(tracker.Update(MakeFrame(s.rgb, s.depth, frame)).present) << frame;
    }
    return frame;
}

// The square comes from 1200 to 800 mm, growing in the image, and its surface becomes a new
// relief of about +-25 mm on every frame, which no rigid model fits. On the tenth failed fit in a
// row (preimage_restart_after_failures) the model is outgrown (its target's masked pixels
// outnumber its surfels twice) or lost, so it is started again from that frame, and the frame
// says so. (The count of nine before it also depends on the scene: the jitter ends on a fit that
// passed, and the model is outgrown by the tenth failure.)
TEST(OtrTracker, ReportsTheFrameItsModelIsStartedAgainFrom) {
    OtrTracker tracker(ParametersWithTable());
    const cv::Point2d centre(130 + kSide / 2.0, 90 + kSide / 2.0);
    int frame =
        TrackAJitteringSquare(tracker, kSize, {centre.x - kSide / 2.0, centre.y - kSide / 2.0}, 10);
    int failed_in_a_row = 0, restarts = 0, failed_before_first_restart = -1;
    double surfels = 0, surfels_restarted = 0;
    for (int k = 0; k < 30; ++k, ++frame) {
        const double z = std::max(800.0, 1200.0 - 40.0 * (k + 1));
        const int side = static_cast<int>(std::lround(kSide * 1200.0 / z));
        const cv::Rect square(static_cast<int>(centre.x - side / 2.0),
                              static_cast<int>(centre.y - side / 2.0), side, side);
        Scene s = RenderSquare(kSize, square.x, square.y, side, true, z);
        cv::Mat relief = RandomMap(square.size(), 100 + k, 3.0);
        cv::Scalar mean, sd;
        cv::meanStdDev(relief, mean, sd);
        cv::Mat depth;
        s.depth(square).convertTo(depth, CV_32F);
        depth += relief * (25.0 / sd[0]);
        depth.convertTo(s.depth(square), CV_16U);
        const TrackResult r = tracker.Update(MakeFrame(s.rgb, s.depth, frame));
        ASSERT_TRUE(r.present) << "frame " << frame;
        const bool passed = Diagnostic(r, "preimage_passed") > 0;
        const bool restarted = Diagnostic(r, "preimage_restarted") > 0;
        if (restarted) {
            EXPECT_FALSE(passed) << "a restarted model was not fitted, frame " << frame;
            if (restarts++ == 0) {
                failed_before_first_restart = failed_in_a_row;
                surfels_restarted = Diagnostic(r, "surfel_count");
            }
            failed_in_a_row = 0;
        } else {
            failed_in_a_row = passed ? 0 : failed_in_a_row + 1;
            if (restarts == 0) surfels = Diagnostic(r, "surfel_count");
        }
    }
    EXPECT_GE(restarts, 1);
    // The new model is the nearer target's: at least half as many surfels again as the old one.
    EXPECT_GT(surfels_restarted, surfels * 1.5);
    // The frame of the tenth failure in a row restarts: nine failed before it.
    EXPECT_EQ(failed_before_first_restart, 9);
}

TEST(OtrTracker, ReportsAbsentWhileTheTargetIsReplacedByBackgroundAndRecovers) {
    OtrTracker tracker(ParametersWithTable());
    const cv::Point2d at(130, 90);
    int frame = TrackAJitteringSquare(tracker, kSize, at, 20);
    Scene s;
    double visible_confidence = 0;
    {
        s = RenderSquare(kSize, at.x, at.y, kSide, true);
        visible_confidence = tracker.Update(MakeFrame(s.rgb, s.depth, frame++)).confidence;
    }
    int absent = 0;
    double gone_confidence = 1e9;
    for (int k = 0; k < 10; ++k, ++frame) {
        s = RenderSquare(kSize, at.x, at.y, kSide, false);
        const TrackResult r = tracker.Update(MakeFrame(s.rgb, s.depth, frame));
        absent += r.present ? 0 : 1;
        gone_confidence = std::min(gone_confidence, r.confidence);
    }
    EXPECT_GE(absent, 9) << "of 10 frames without the target";
    EXPECT_LT(gone_confidence, 0.67);
    EXPECT_GT(visible_confidence, 0.67);
    // Back where it was lost.
    int present_again = 0;
    TrackResult last;
    for (int k = 0; k < 5; ++k, ++frame) {
        s = RenderSquare(kSize, at.x, at.y, kSide, true);
        last = tracker.Update(MakeFrame(s.rgb, s.depth, frame));
        present_again += last.present ? 1 : 0;
    }
    EXPECT_GE(present_again, 4);
    EXPECT_GT(Iou(last.box, RgbdbenchBox{at.x, at.y, kSide, kSide}), 0.7);
}

// The target vanishes and comes back 480 px away, beyond the largest square region (twice the
// template's 192 px) of the re-detection without snapshots: only view_specific's region, grown
// by alpha_s per lost frame and clipped to the image, reaches it. Returns the frames from
// re-appearance to re-acquisition (-1: none in 40), and counts the frames reported present
// while hidden and, after it reappeared, present somewhere else.
int FramesToReacquireFarAway(const std::string& parameters, int* present_hidden,
                             int* present_elsewhere) {
    const cv::Size size(640, 240);
    OtrTracker tracker(parameters);
    const cv::Point2d at(40, 90), far(520, 120);
    int frame = TrackAJitteringSquare(tracker, size, at, 15);
    Scene s;
    *present_hidden = *present_elsewhere = 0;
    for (int k = 0; k < 12; ++k, ++frame) {
        s = RenderSquare(size, at.x, at.y, kSide, false);
        *present_hidden += tracker.Update(MakeFrame(s.rgb, s.depth, frame)).present ? 1 : 0;
    }
    for (int k = 0; k < 40; ++k, ++frame) {
        s = RenderSquare(size, far.x, far.y, kSide, true);
        const TrackResult r = tracker.Update(MakeFrame(s.rgb, s.depth, frame));
        if (r.present && Iou(r.box, RgbdbenchBox{far.x, far.y, kSide, kSide}) > 0.5) return k;
        *present_elsewhere += r.present ? 1 : 0;
    }
    return -1;
}

std::string WithKey(std::string json, const std::string& key_value) {
    if (key_value.empty()) return json;
    json.insert(1, key_value + (json.size() > 2 ? ", " : ""));
    return json;
}

TEST(OtrTracker, AnUnboundedReDetectionReachesATargetFarFromWhereItWasLost) {
    int hidden = 0, elsewhere = 0;
    // (Snapshots from the first frames: the scene is shorter than the presence history.)
    const std::string unbounded =
        WithKey(ParametersWithTable(), "\"redetection_max_factor\": 100, "
                                       "\"snapshot_min_history_frames\": 0");
    const int frames = FramesToReacquireFarAway(unbounded, &hidden, &elsewhere);
    EXPECT_GE(frames, 0) << "never re-acquired";
    // 480 px to the far target's centre needs the region's half side to grow from 96 px to
    // ~500 px: 1.07^k >= 5.2, k ~ 25 lost frames, 12 of them before it reappears.
    EXPECT_LE(frames, 20);
    // The first hidden frame is still judged by tracking's presence rule (lost when both
    // cues fire); from then on by re-detection's (found when both pass).
    EXPECT_LE(hidden, 1);
    EXPECT_EQ(elsewhere, 0);
    // Without snapshots too; and a region bounded at twice the template cannot.
    EXPECT_GE(FramesToReacquireFarAway(WithKey(unbounded, "\"view_specific\": false"), &hidden,
                                       &elsewhere),
              0);
    EXPECT_EQ(
        FramesToReacquireFarAway(WithKey(ParametersWithTable(), "\"redetection_max_factor\": 2"),
                                 &hidden, &elsewhere),
        -1);
}

// A twin of the target (same colours, its own print, same size) at 700 mm passes in front of
// the target at 1200 mm from left to right and goes on. Returns the IoU with the target after
// the twin has gone; counts the frames reported present on something else than the target
// (IoU < 0.5) while the twin passed, the frames reported absent, and those that learned while
// the twin covered more than a third of the box.
struct TwinPass {
    double final_iou = 0;
    int present_elsewhere = 0, absent = 0, learned_while_covered = 0;
};
TwinPass PassATwinInFront(const std::string& parameters) {
    OtrTracker tracker(parameters);
    const cv::Point2d at(130, 90);
    const RgbdbenchBox truth{at.x, at.y, kSide, kSide};
    int frame = TrackAJitteringSquare(tracker, kSize, at, 25);
    TwinPass out;
    TrackResult r;
    for (double x = 40; x <= 280; x += 8, ++frame) {
        Scene s = RenderSquare(kSize, at.x, at.y, kSide, true);
        PaintSquare(s, x, at.y + 4, kSide, 700, 6);
        r = tracker.Update(MakeFrame(s.rgb, s.depth, frame));
        const double learning = Diagnostic(r, "learning");
        const double covered = std::max(0.0, kSide - std::abs(x - at.x)) / kSide;
        if (covered > 1.0 / 3 && learning > 0) ++out.learned_while_covered;
        if (!r.present) ++out.absent;
        else if (Iou(r.box, truth) < 0.5) ++out.present_elsewhere;
    }
    for (int k = 0; k < 5; ++k, ++frame) {
        const Scene s = RenderSquare(kSize, at.x, at.y, kSide, true);
        r = tracker.Update(MakeFrame(s.rgb, s.depth, frame));
    }
    out.final_iou = r.present ? Iou(r.box, truth) : 0.0;
    return out;
}

TEST(OtrTracker, ATwinPassingInFrontHidesTheTargetAndIsNotFollowed) {
    // With our undilated, area-resampled learning mask, the one this scene was built for: with
    // the authors' (the default, one cell wider) the tracker here does not follow the twin
    // even without the cue, so the two control runs below would show nothing.
    const std::string three_d_vs =
        WithKey(ParametersWithTable(), "\"preimage\": false, \"view_specific\": false, "
                                       "\"mask_resampling\": \"area\", \"mask_dilation_cells\": 0");
    const TwinPass with_depth = PassATwinInFront(three_d_vs);
    EXPECT_EQ(with_depth.learned_while_covered, 0);
    EXPECT_GE(with_depth.absent, 3) << "the target was hidden";
    EXPECT_EQ(with_depth.present_elsewhere, 0);
    EXPECT_GT(with_depth.final_iou, 0.7);
    // Without the occluder cue the tracker takes the twin for the target and follows it
    // (until it loses the twin, and re-detection finds the target again).
    const TwinPass without = PassATwinInFront(WithKey(three_d_vs, "\"use_occluder_cue\": false"));
    EXPECT_GT(without.present_elsewhere, 10);
    // Nor is pausing the learning enough: the twin looks like the target, only depth says
    // that it is not.
    const TwinPass pausing_only =
        PassATwinInFront(WithKey(three_d_vs, "\"occluder_hidden_ratio\": 1.0"));
    EXPECT_GT(pausing_only.present_elsewhere, 10);
}

// The target (at 1200 mm) vanishes for gone_frames, and a lookalike (the same print) stands
// farther away, at 2400 mm, at `lookalike`; then the target is back where it was (the lookalike
// staying, or gone with the target jittering in place). Counts the frames reported present on
// the lookalike while the target is gone, and returns the frames from the target's return to
// its re-acquisition (-1: none in 15).
struct LookalikeScene {
    cv::Point2d at, lookalike;
    int gone_frames = 12;
    bool lookalike_stays = true;  // false: it goes when the target returns, jittering
};

int ReacquiredAfterALookalikeBehind(const std::string& parameters, const LookalikeScene& scene,
                                    int* present_on_lookalike) {
    OtrTracker tracker(parameters);
    const cv::Point2d at = scene.at, lookalike = scene.lookalike;
    const RgbdbenchBox truth{at.x, at.y, kSide, kSide},
        decoy{lookalike.x, lookalike.y, kSide, kSide};
    int frame = TrackAJitteringSquare(tracker, kSize, at, 20);
    *present_on_lookalike = 0;
    for (int k = 0; k < scene.gone_frames; ++k, ++frame) {
        Scene s = RenderSquare(kSize, at.x, at.y, kSide, false);
        testing::PaintSquare(s, lookalike.x, lookalike.y, kSide, 2400);
        const TrackResult r = tracker.Update(MakeFrame(s.rgb, s.depth, frame));
        if (r.present && Iou(r.box, decoy) > 0.3) ++*present_on_lookalike;
    }
    for (int k = 0; k < 15; ++k, ++frame) {
        const double x = scene.lookalike_stays ? at.x : at.x + (frame % 3);
        Scene s = RenderSquare(kSize, x, at.y, kSide, true);
        if (scene.lookalike_stays) testing::PaintSquare(s, lookalike.x, lookalike.y, kSide, 2400);
        const TrackResult r = tracker.Update(MakeFrame(s.rgb, s.depth, frame));
        if (r.present && Iou(r.box, truth) > 0.5) return k;
    }
    return -1;
}

// The three variants' parameters for the lookalike scenes. The lookalike is drawn as large as
// the target though it is twice as far (a larger twin), and the re-detected scale is the last
// one, so that the filter answers it as it would the target and only depth tells them apart;
// snapshots are kept from the first frames (the scenes are shorter than the presence history).
constexpr const char* kVariants[] = {"", "\"view_specific\": false",
                                     "\"preimage\": false, \"view_specific\": false"};
std::string LookalikeParameters(const char* variant) {
    return WithKey(WithKey(ParametersWithTable(), variant),
                   "\"redetection_depth_scale\": false, \"snapshot_min_history_frames\": 0");
}

int ALookalikeBehind(const std::string& parameters, int* present_on_lookalike) {
    return ReacquiredAfterALookalikeBehind(parameters, {{110, 90}, {190, 100}},
                                           present_on_lookalike);
}

TEST(OtrTracker, WithTheDepthGateALookalikeBehindTheLostTargetIsNotTakenForIt) {
    for (const char* variant : kVariants) {
        SCOPED_TRACE(variant);
        const std::string base = LookalikeParameters(variant);
        int on_lookalike = 0;
        const int gated = ALookalikeBehind(
            WithKey(base, "\"redetection_needs_target_depth\": true"), &on_lookalike);
        EXPECT_EQ(on_lookalike, 0);
        EXPECT_GE(gated, 0) << "the target was not re-acquired";
        EXPECT_LE(gated, 2);
        // Without the gate the tracker takes the lookalike and stays on it (if a later change
        // to re-detection tells them apart by itself, this scene no longer tests the gate).
        const int ungated = ALookalikeBehind(
            WithKey(base, "\"redetection_needs_target_depth\": false"), &on_lookalike);
        EXPECT_GE(on_lookalike, 8) << "without the gate the lookalike is not taken: the scene "
                                      "shows nothing";
        EXPECT_EQ(ungated, -1);
    }
}

// The lookalike a few pixels beside the target for 8 frames, so that the tracker, not yet lost,
// slips onto it; then it goes and the target is back where it was.
int SlipsOntoALookalikeBehind(const std::string& parameters, int* present_on_lookalike) {
    return ReacquiredAfterALookalikeBehind(parameters, {{120, 90}, {132, 94}, 8, false},
                                           present_on_lookalike);
}

TEST(OtrTracker, ATargetWhoseBoxSlippedBehindItIsFoundAgainWhenItReturns) {
    for (const char* variant : kVariants) {
        SCOPED_TRACE(variant);
        const std::string base = LookalikeParameters(variant);
        const auto run = [&](const char* rule, int* on_lookalike) {
            return SlipsOntoALookalikeBehind(
                WithKey(base, std::string("\"tracked_behind\": \"") + rule + "\""), on_lookalike);
        };
        int on_lookalike = 0;
        // Ignored: the tracker follows the lookalike with confidence, the occluder cue's
        // reference depth goes with it, and the target, back and nearer, reads as its own
        // occluder (if a later change tells them apart by itself, this scene shows nothing).
        EXPECT_EQ(run("ignored", &on_lookalike), -1);
        EXPECT_GE(on_lookalike, 6) << "the tracker did not slip onto the lookalike";
        // Not confident: it still follows the lookalike, but the reference stays the target's.
        const int not_confident = run("not_confident", &on_lookalike);
        EXPECT_GE(not_confident, 0) << "the target was not re-acquired";
        EXPECT_LE(not_confident, 2);
        EXPECT_GE(on_lookalike, 6);
        // Lost: the lookalike is never reported, and the target is found again.
        const int lost = run("lost", &on_lookalike);
        EXPECT_EQ(on_lookalike, 0);
        EXPECT_GE(lost, 0);
        EXPECT_LE(lost, 2);
    }
}

TEST(OtrTracker, WorksWithoutDepth) {
    OtrTracker tracker("{}");
    Scene s = RenderSquare(kSize, Path(0).x, Path(0).y, kSide, true);
    tracker.Init(MakeFrame(s.rgb, cv::Mat(), 0), RgbdbenchBox{Path(0).x, Path(0).y, kSide, kSide});
    TrackResult r;
    for (int i = 1; i < 30; ++i) {
        s = RenderSquare(kSize, Path(i).x, Path(i).y, kSide, true);
        r = tracker.Update(MakeFrame(s.rgb, cv::Mat(), i));
    }
    ASSERT_TRUE(r.present);
    EXPECT_GT(Iou(r.box, RgbdbenchBox{Path(29).x, Path(29).y, kSide, kSide}), 0.6);
}

TEST(OtrTracker, BadColorNamesPathIsABadParameter) {
    EXPECT_THROW(OtrTracker(R"({"color_names_path": "/nonexistent/w2crs.txt"})"), BadParameters);
}

TEST(OtrTracker, DefaultsTrackWithTheBuiltInColorNamesTable) {
    EXPECT_TRUE(OtrTracker("{}").HasColorNames());
    EXPECT_TRUE(OtrTracker(ParametersWithTable()).HasColorNames());
    EXPECT_FALSE(OtrTracker(R"({"use_color_names": false})").HasColorNames());
}

}  // namespace
}  // namespace rgbdbench::otr
