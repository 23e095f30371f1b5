// The promises of the default suite's revisit sequences (harness/synth/RevisitSequences.h),
// checked on the scripts themselves: the poses they place the target at, and the target's
// visible fraction measured by rendering every frame at a quarter of the resolution (the
// visible fraction does not depend on the resolution beyond a few pixels of edge).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "harness/synth/Rasterizer.h"
#include "harness/synth/SuiteWriter.h"

namespace rgbdbench::synth {
namespace {

constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;

SequenceScript Script(const std::string& name, uint32_t seed = 1) {
    for (SequenceScript& s : MakeSuite("default", seed))
        if (s.name == name) return std::move(s);
    ADD_FAILURE() << "no sequence " << name << " in the default suite";
    return {};
}

std::vector<Eigen::Isometry3d> Poses(const SequenceScript& script) {
    std::vector<Eigen::Isometry3d> poses;
    for (int i = 0; i < script.frame_count; ++i)
        poses.push_back(TargetCameraFromObject(script.frame_at(i)));
    return poses;
}

// The direction from the object to the camera, in the object's frame: what side of the object
// the camera sees (parallax included, unlike the rotation alone).
Eigen::Vector3d ViewDirection(const Eigen::Isometry3d& camera_from_object) {
    return (camera_from_object.inverse().translation()).normalized();
}

double ViewAngleDeg(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
    return std::acos(std::clamp(ViewDirection(a).dot(ViewDirection(b)), -1.0, 1.0)) * kRadToDeg;
}

double RotationAngleDeg(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
    return Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle() * kRadToDeg;
}

// The side of the object the camera is on, as an angle about the object's vertical (y) axis:
// 0 in front (-z), 90 on its +x side. Elevation does not count.
double AzimuthDeg(const Eigen::Isometry3d& camera_from_object) {
    const Eigen::Vector3d v = ViewDirection(camera_from_object);
    return std::atan2(v.x(), -v.z()) * kRadToDeg;
}

// b's azimuth minus a's, in (-180, 180].
double AzimuthStepDeg(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
    double d = AzimuthDeg(b) - AzimuthDeg(a);
    while (d > 180) d -= 360;
    while (d <= -180) d += 360;
    return d;
}

struct FrameTruth {
    double visible_fraction = 0;
    cv::Rect box;  // bounding box of the visible target, full-resolution pixels
};

FrameTruth TruthAtQuarterResolution(const SequenceScript& script, int frame) {
    FrameScene scene = script.frame_at(frame);
    PinholeCamera& k = scene.camera;
    k.width_px /= 4;
    k.height_px /= 4;
    k.fx /= 4;
    k.fy /= 4;
    k.cx = (k.cx + 0.5) / 4 - 0.5;
    k.cy = (k.cy + 0.5) / 4 - 0.5;
    const SequenceTruth truth =
        ComputeTruth(scene, RenderScene(scene), *script.target_mesh, SynthParams{});
    FrameTruth out;
    out.visible_fraction = truth.visible_fraction;
    if (cv::countNonZero(truth.mask) > 0) {
        const cv::Rect r = cv::boundingRect(truth.mask);
        out.box = cv::Rect(r.x * 4, r.y * 4, r.width * 4, r.height * 4);
    }
    return out;
}

std::vector<FrameTruth> Truths(const SequenceScript& script) {
    std::vector<FrameTruth> truths;
    for (int i = 0; i < script.frame_count; ++i)
        truths.push_back(TruthAtQuarterResolution(script, i));
    return truths;
}

struct Interval {
    int first, last;  // inclusive
    int Length() const { return last - first + 1; }
};

// Maximal runs of frames whose visible fraction is below threshold.
std::vector<Interval> HiddenIntervals(const std::vector<FrameTruth>& truths,
                                      double threshold = 0.1) {
    std::vector<Interval> runs;
    for (int i = 0; i < static_cast<int>(truths.size()); ++i) {
        if (truths[i].visible_fraction >= threshold) continue;
        if (!runs.empty() && runs.back().last == i - 1) runs.back().last = i;
        else runs.push_back({i, i});
    }
    return runs;
}

// A full turn: the camera goes once round the object, sees its far side, and the last
// hold_frames frames show the first view again (within tolerance_deg).
void ExpectFullTurnBackToTheFirstView(const std::string& name, int hold_frames,
                                      double tolerance_deg) {
    SCOPED_TRACE(name);
    const SequenceScript script = Script(name);
    const auto poses = Poses(script);
    ASSERT_GE(static_cast<int>(poses.size()), hold_frames + 100);
    double turned = 0, farthest = 0;
    for (size_t i = 1; i < poses.size(); ++i) {
        turned += AzimuthStepDeg(poses[i - 1], poses[i]);
        farthest = std::max(farthest, std::abs(AzimuthStepDeg(poses[0], poses[i])));
    }
    EXPECT_NEAR(std::abs(turned), 360.0, 5.0);  // once round (give or take the parallax of a drift)
    EXPECT_GT(farthest, 175.0);
    for (int i = script.frame_count - hold_frames; i < script.frame_count; ++i) {
        EXPECT_LT(ViewAngleDeg(poses[0], poses[i]), tolerance_deg) << "frame " << i + 1;
        EXPECT_LT(RotationAngleDeg(poses[0], poses[i]), tolerance_deg + 3) << "frame " << i + 1;
    }
    // Visible all along (sampled), never clipped by the image border for long.
    for (int i = 0; i < script.frame_count; i += 10)
        EXPECT_GT(TruthAtQuarterResolution(script, i).visible_fraction, 0.9) << "frame " << i + 1;
}

TEST(RevisitSequences, TheTurntableTurnsOnceAndStaysOnTheFirstView) {
    ExpectFullTurnBackToTheFirstView("toy_turntable", 55, 5.0);
}

TEST(RevisitSequences, TheOrbitGoesRoundOnceAndEndsOnTheFirstView) {
    ExpectFullTurnBackToTheFirstView("carton_orbit", 25, 5.0);
}

TEST(RevisitSequences, AViewSeenLongBeforeComesBackAfterAFullOcclusion) {
    const SequenceScript script = Script("kettle_revisit");
    const auto poses = Poses(script);
    const auto truths = Truths(script);
    const auto hidden = HiddenIntervals(truths);
    ASSERT_GE(hidden.size(), 3u);
    const Interval longest = *std::max_element(
        hidden.begin(), hidden.end(),
        [](const Interval& a, const Interval& b) { return a.Length() < b.Length(); });
    EXPECT_GE(longest.Length(), 15);
    const int before = longest.first - 1, after = longest.last + 1;
    ASSERT_GT(before, 100);
    ASSERT_LT(after, script.frame_count - 50);
    EXPECT_GT(truths[after + 5].visible_fraction, 0.9);
    // The view coming back is not the last one seen, nor any of the 40 frames before the
    // occlusion; it is one seen more than 100 frames before, within 5 deg.
    EXPECT_GT(std::abs(AzimuthStepDeg(poses[before], poses[after])), 150.0);
    for (int i = before - 40; i <= before; ++i)
        EXPECT_GT(std::abs(AzimuthStepDeg(poses[i], poses[after])), 120.0) << "frame " << i + 1;
    double closest_early = 180;
    for (int i = 0; i < before - 100; ++i)
        closest_early = std::min(closest_early, ViewAngleDeg(poses[i], poses[after]));
    EXPECT_LT(closest_early, 5.0);
    // The partial occlusion by the arm: a visible fraction between 0.3 and 0.9 early on.
    const auto partly = std::count_if(truths.begin(), truths.begin() + 60, [](const FrameTruth& t) {
        return t.visible_fraction > 0.3 && t.visible_fraction < 0.9;
    });
    EXPECT_GE(partly, 3);
}

TEST(RevisitSequences, LongSequencesHaveRepeatedFullOcclusions) {
    for (const auto& [name, occlusions] :
         {std::pair{std::string("mug_occlusions"), 5}, {"kettle_revisit", 3}}) {
        SCOPED_TRACE(name);
        const SequenceScript script = Script(name);
        EXPECT_GE(script.frame_count, 300);
        const auto truths = Truths(script);
        const auto hidden = HiddenIntervals(truths);
        EXPECT_GE(static_cast<int>(hidden.size()), occlusions);
        // Each occlusion ends, and the target is well visible (> 50%) between any two.
        for (size_t k = 0; k < hidden.size(); ++k) {
            EXPECT_LT(hidden[k].last, script.frame_count - 10);
            EXPECT_LT(hidden[k].Length(), 60);  // 1.4 s at most: an occlusion, not an exit
            if (k == 0) continue;
            double best = 0;
            for (int i = hidden[k - 1].last + 1; i < hidden[k].first; ++i)
                best = std::max(best, truths[i].visible_fraction);
            EXPECT_GT(best, 0.5) << "between occlusions " << k << " and " << k + 1;
        }
        EXPECT_GT(truths[0].visible_fraction, 0.9);
    }
}

TEST(RevisitSequences, TheTippedBottleChangesAspectAndScaleAndEndsUpright) {
    const SequenceScript script = Script("bottle_tipping");
    const auto truths = Truths(script);
    double min_aspect = 1e9, max_aspect = 0, min_area = 1e12, max_area = 0;
    for (const FrameTruth& t : truths) {
        ASSERT_GT(t.visible_fraction, 0.9);
        const double aspect = static_cast<double>(t.box.width) / t.box.height;
        min_aspect = std::min(min_aspect, aspect);
        max_aspect = std::max(max_aspect, aspect);
        min_area = std::min(min_area, static_cast<double>(t.box.area()));
        max_area = std::max(max_area, static_cast<double>(t.box.area()));
    }
    EXPECT_LT(min_aspect, 0.4);
    EXPECT_GT(max_aspect, 2.5);
    EXPECT_GT(max_area / min_area, 4.0);
    const cv::Rect last = truths.back().box;
    EXPECT_LT(static_cast<double>(last.width) / last.height, 0.5);
}

TEST(RevisitSequences, EveryDefaultSequenceHasCategoriesOfEachKind) {
    const std::vector<std::pair<std::string, std::string>> kinds = {
        {"large", "small"}, {"slow", "fast"}, {"occlusion", "no_occlusion"}, {"passive", "active"}};
    for (const SequenceScript& s : MakeSuite("default", 1)) {
        SCOPED_TRACE(s.name);
        auto has = [&](const std::string& c) {
            return std::count(s.categories.begin(), s.categories.end(), c) == 1;
        };
        EXPECT_TRUE(has("rigid"));
        for (const auto& [a, b] : kinds) EXPECT_TRUE(has(a) != has(b)) << a << " / " << b;
    }
}

}  // namespace
}  // namespace rgbdbench::synth
