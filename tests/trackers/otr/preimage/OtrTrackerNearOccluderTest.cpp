// lost_after_failed_fits: a ball rolls behind a board of its own colour that stands just in
// front of it, well inside the occluder cue's margin, so that depth does not call the board an
// occluder and the segmentation takes it for the ball (the suite's mug_occlusions, where the
// mug passes behind a bottle 12 cm in front of it, docs/results.md). The filter answers the
// board weakly; only the 3D model, a sphere that no longer fits, says that the box holds
// something else.
#include <gtest/gtest.h>

#include <string>

#include "OtrTracker.h"
#include "RenderedObject.h"
#include "TrackDiagnostics.h"

namespace rgbdbench::preimage {
namespace {

using namespace testing;
using otr::testing::Diagnostic;

// The ball (8 cm radius, 1.2 m away) rolls right for 25 frames until it is behind the board
// (by default 1.1 m away: 2 cm in front of the ball's nearest point), stays there 20 frames,
// and rolls back out to where it started in 25.
constexpr int kIn = 25, kStay = 20, kFrames = 2 * kIn + kStay;
constexpr float kLeft = -0.16f, kBehind = 0.10f;

float BallX(int i) {
    if (i <= kIn) return kLeft + (kBehind - kLeft) * static_cast<float>(i) / kIn;
    if (i <= kIn + kStay) return kBehind;
    return kBehind + (kLeft - kBehind) * static_cast<float>(i - kIn - kStay) / kIn;
}

struct NearOccluderRun {
    int hidden = 0;               // frames on which the ball is hidden
    int on_board = 0;             // ... reported present (the box can only be on the board)
    int back = 0;                 // the last 15 frames, reported with the box's centre on the ball
                                  // (on where the whole ball is, hidden in part or not)
    int reported_back = 0;        // the last 15 frames reported present
    int lost_by_failed_fits = 0;  // frames whose verdict_rule says the failed-fit rule lost it
};

NearOccluderRun TrackPastTheBoard(const std::string& parameters, float board_z = 1.1f) {
    const auto ball = TexturedSphere(0.08f);
    const auto board = TexturedBoard(0.26f, 0.30f, kSphereColour, 21);
    const Eigen::Isometry3f board_pose = PoseAt(kBehind, 0.0f, board_z, 0.0f, 0.0f);
    otr::OtrTracker tracker(parameters);
    RenderedView view = RenderWith(ball, PoseAt(BallX(0), 0.0f, 1.2f, 0, 0), board, board_pose);
    tracker.Init(FrameOf(view, 0), BoxOf(view.mask));
    NearOccluderRun run;
    for (int i = 1; i <= kFrames; ++i) {
        view = RenderWith(ball, PoseAt(BallX(i), 0.0f, 1.2f, 6.0f * i, 0), board, board_pose);
        const TrackResult r = tracker.Update(FrameOf(view, i));
        const int visible = cv::countNonZero(view.mask);
        if (Diagnostic(r, "verdict_rule") ==
            static_cast<double>(otr::VerdictRule::kLostByFailedFits))
            ++run.lost_by_failed_fits;
        if (visible < 50) {
            ++run.hidden;
            run.on_board += r.present ? 1 : 0;
        }
        if (i > kFrames - 15) {
            run.reported_back += r.present ? 1 : 0;
            if (!r.present || visible < 50) continue;
            // The whole ball's box (the board may still hide part of it).
            const RgbdbenchBox t = BoxOf(Render(ball, PoseAt(BallX(i), 0.0f, 1.2f, 0, 0)).mask);
            const double cx = r.box.x + r.box.w / 2, cy = r.box.y + r.box.h / 2;
            if (cx >= t.x && cx <= t.x + t.w && cy >= t.y && cy <= t.y + t.h) ++run.back;
        }
    }
    return run;
}

TEST(OtrTrackerNearOccluder, TheModelThatNoLongerFitsLosesTheTargetAtTheBoard) {
    // Without the rule the tracker reports the board as the ball on every frame the ball is
    // hidden, and is still on it when the ball rolls out again.
    const NearOccluderRun off = TrackPastTheBoard(R"({"lost_after_failed_fits": 0})");
    ASSERT_GE(off.hidden, 25);
    EXPECT_GE(off.on_board, off.hidden - 2);
    EXPECT_LE(off.back, 6)
        << "the box's centre is on the ball only while the ball passes the board";
    EXPECT_GE(off.reported_back, 13) << "reported, but on the board";
    EXPECT_EQ(off.lost_by_failed_fits, 0);
    // With it, at any depth, the target is lost at the board and found again when the ball
    // comes back.
    for (const int k : {1, 3}) {  // the last fit failed, and three in a row
        const NearOccluderRun on = TrackPastTheBoard(
            R"({"lost_after_failed_fits_reach_mm": 0, "lost_after_failed_fits": )" +
            std::to_string(k) + "}");
        EXPECT_EQ(on.hidden, off.hidden);
        EXPECT_LE(on.on_board, 4) << k;
        EXPECT_GE(on.lost_by_failed_fits, 1) << k << ": the diagnostic names the rule";
        EXPECT_GE(on.back, 13) << k;
        EXPECT_LE(on.reported_back - on.back, 2) << k << ": reported off the ball";
    }
}

TEST(OtrTrackerNearOccluder, WithTheDefaultsOnlyASurfaceOutOfTheTargetsReachLosesIt) {
    // The defaults ask depth too (lost_after_failed_fits_reach_mm): the median depth of the
    // box's pixels must have stepped out of the target's reach, more than 60 mm (+ 10 per
    // frame it did not move) from the depth followed so far, the ball's own median (about
    // 1.14 m). A board 1.03 or 1.05 m away (9 or 7 cm in front of the ball's nearest point,
    // still inside the occluder cue's 200 mm margin, so not "in front") is such a step: the
    // ball is lost at the board and found again after it.
    const NearOccluderRun off = TrackPastTheBoard(R"({"lost_after_failed_fits": 0})", 1.05f);
    ASSERT_GE(off.hidden, 25);
    EXPECT_GE(off.on_board, off.hidden - 2) << "without the rule, the board is the ball";
    EXPECT_LE(off.back, 6);
    for (const float z : {1.03f, 1.05f}) {
        const NearOccluderRun out_of_reach = TrackPastTheBoard("{}", z);
        EXPECT_EQ(out_of_reach.hidden, off.hidden) << z;
        EXPECT_LE(out_of_reach.on_board, 4) << z;
        EXPECT_GE(out_of_reach.lost_by_failed_fits, 1) << z << ": the diagnostic names the rule";
        EXPECT_GE(out_of_reach.back, 13) << z;
        EXPECT_LE(out_of_reach.reported_back - out_of_reach.back, 2)
            << z << ": reported off the ball";
    }
    // A board 5 or 2 cm in front of the nearest point is not caught (at 1.07 m it is some 70 mm
    // from the ball's median, yet never a step out of reach on a frame where the rest of the
    // rule holds): depth cannot tell it from the ball, and the box stays on it (the price of
    // not losing a target whose fit fails at its own depth, such as PTB bag1's deforming bag).
    for (const float z : {1.07f, 1.1f}) {
        const NearOccluderRun within_reach = TrackPastTheBoard("{}", z);
        EXPECT_GE(within_reach.on_board, within_reach.hidden - 2) << z;
        EXPECT_LE(within_reach.back, 6) << z;
        EXPECT_EQ(within_reach.lost_by_failed_fits, 0) << z;
    }
}

}  // namespace
}  // namespace rgbdbench::preimage
