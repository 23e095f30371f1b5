// recovery_ratio_at_target_depth: a board turning round in place shows its back, whose pattern
// is only 30% its front's. The tracker loses it while it is edge-on, and the filter answers the
// back at about half its typical peak (q 0.5, below the 0.67 the response alone needs). At the
// board's own depth the rule finds it again and learns the back; without it the tracker waits
// for a front that never comes (the suite's book_turn and kettle_revisit, docs/results.md).
#include <gtest/gtest.h>

#include <string>

#include "OtrTracker.h"
#include "RenderedObject.h"

namespace rgbdbench::preimage {
namespace {

using namespace testing;

constexpr int kFrames = 60;

// 0 -> 90 degrees of yaw over frames 0-15, edge-on until frame 20, on to 180 by frame 35, then
// the back held still, 1 m away in front of the wall 2.5 m away.
float YawAt(int i) {
    if (i <= 15) return 6.0f * static_cast<float>(i);
    if (i <= 20) return 90.0f;
    if (i <= 35) return 90.0f + 6.0f * static_cast<float>(i - 20);
    return 180.0f;
}

bool CentreInside(const RgbdbenchBox& b, const RgbdbenchBox& t) {
    const double cx = b.x + b.w / 2, cy = b.y + b.h / 2;
    return cx >= t.x && cx <= t.x + t.w && cy >= t.y && cy <= t.y + t.h;
}

struct TurnRoundRun {
    bool lost_edge_on = false;  // absent on some frame 16-20
    int back_found = 0;         // frames 41-60 reported at the board
    int misplaced = 0;          // frames reported with the box's centre off the board
};

TurnRoundRun TrackTheTurnRound(const std::string& parameters) {
    const auto board = TwoFacedBoard(0.20f, 0.28f, 0.3f);
    otr::OtrTracker tracker(parameters);
    RenderedView view = Render(board, PoseAt(0.0f, 0.0f, 1.0f, YawAt(0), 0.0f));
    tracker.Init(FrameOf(view, 0), BoxOf(view.mask));
    TurnRoundRun run;
    for (int i = 1; i <= kFrames; ++i) {
        view = Render(board, PoseAt(0.0f, 0.0f, 1.0f, YawAt(i), 0.0f));
        const TrackResult r = tracker.Update(FrameOf(view, i));
        if (i >= 16 && i <= 20 && !r.present) run.lost_edge_on = true;
        const bool at_board = r.present && CentreInside(r.box, BoxOf(view.mask));
        if (i > 40 && at_board) ++run.back_found;
        if (r.present && !at_board && i > 20) ++run.misplaced;
    }
    return run;
}

TEST(OtrTrackerTurnAround, AtItsOwnDepthATurnedTargetIsFoundAgainShowingItsBack) {
    const TurnRoundRun off = TrackTheTurnRound(R"({"recovery_ratio_at_target_depth": 0})");
    ASSERT_TRUE(off.lost_edge_on) << "the scene must lose the board while it is edge-on";
    EXPECT_EQ(off.back_found, 0) << "the response alone never takes the back";
    const TurnRoundRun on = TrackTheTurnRound("{}");  // the default, 0.45
    ASSERT_TRUE(on.lost_edge_on);
    EXPECT_EQ(on.back_found, kFrames - 40) << "found again and kept, learning the back";
    EXPECT_EQ(on.misplaced, 0);
}

}  // namespace
}  // namespace rgbdbench::preimage
