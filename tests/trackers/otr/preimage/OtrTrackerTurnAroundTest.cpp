// recovery_ratio_at_target_depth: a board is hidden while it turns round in place, and comes
// back showing its other face, whose pattern shares only part of the face it showed first
// (TwoFacedBoard). The filter answers that face below the 0.67 the response alone needs. At the
// board's own depth the rule finds it again and learns that face; without it the tracker waits
// for the first face, which never comes back (the suite's book_turn and kettle_revisit,
// docs/results.md).
#include <gtest/gtest.h>

#include <string>

#include "OtrTracker.h"
#include "RenderedObject.h"
#include "TrackDiagnostics.h"

namespace rgbdbench::preimage {
namespace {

using namespace testing;
using otr::testing::Diagnostic;

// Shown (its first face) for 15 frames, hidden for 10 while it turns round, then its other face
// for 30, 1 m away in front of the wall 2.5 m away.
constexpr int kShown = 15, kHidden = 10, kFrames = 55;

bool CentreInside(const RgbdbenchBox& b, const RgbdbenchBox& t) {
    const double cx = b.x + b.w / 2, cy = b.y + b.h / 2;
    return cx >= t.x && cx <= t.x + t.w && cy >= t.y && cy <= t.y + t.h;
}

struct TurnRoundRun {
    int lost = 0;        // hidden frames reported absent
    int back_found = 0;  // the last 20 frames reported at the board
    int misplaced = 0;   // frames reported with the box's centre off the board
    double q_back = 0;   // q_t on the first frame of the other face
};

// likeness: the other face's share of the first face's pattern (TwoFacedBoard).
TurnRoundRun TrackTheTurnRound(const std::string& parameters, float likeness) {
    const auto board = TwoFacedBoard(0.20f, 0.28f, likeness);
    const auto pose = [](float yaw) { return PoseAt(0.0f, 0.0f, 1.0f, yaw, 0.0f); };
    otr::OtrTracker tracker(parameters);
    RenderedView view = Render(board, pose(0));
    tracker.Init(FrameOf(view, 0), BoxOf(view.mask));
    TurnRoundRun run;
    for (int i = 1; i <= kFrames; ++i) {
        const bool hidden = i > kShown && i <= kShown + kHidden;
        view = Render(hidden ? nullptr : board, pose(i <= kShown ? 0.0f : 180.0f));
        const TrackResult r = tracker.Update(FrameOf(view, i));
        if (hidden) {
            run.lost += r.present ? 0 : 1;
            continue;
        }
        if (i == kShown + kHidden + 1) run.q_back = Diagnostic(r, "q_t");
        const bool at_board = r.present && CentreInside(r.box, BoxOf(view.mask));
        if (i > kFrames - 20 && at_board) ++run.back_found;
        if (r.present && !at_board) ++run.misplaced;
    }
    return run;
}

TEST(OtrTrackerTurnAround, AtItsOwnDepthATurnedTargetIsFoundAgainShowingItsBack) {
    // The other face 35% like the first: q about 0.5 on its first frame.
    const TurnRoundRun off = TrackTheTurnRound(R"({"recovery_ratio_at_target_depth": 0})", 0.35f);
    ASSERT_GE(off.lost, kHidden - 2) << "the scene must lose the board while it is hidden";
    ASSERT_GT(off.q_back, 0.45);
    ASSERT_LT(off.q_back, 0.67);
    EXPECT_EQ(off.back_found, 0) << "the response alone never takes the other face";
    const TurnRoundRun on = TrackTheTurnRound("{}", 0.35f);  // the default, 0.45
    EXPECT_EQ(on.back_found, 20) << "found again and kept, learning the other face";
    EXPECT_EQ(on.misplaced, 0);
    // Only 20% alike (q about 0.4): below the rule's ratio, it is not taken either.
    const TurnRoundRun unlike = TrackTheTurnRound("{}", 0.2f);
    ASSERT_LT(unlike.q_back, 0.45);
    EXPECT_EQ(unlike.back_found, 0);
}

}  // namespace
}  // namespace rgbdbench::preimage
