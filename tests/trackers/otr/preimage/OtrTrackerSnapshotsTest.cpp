// View-specific snapshots inside the tracker (OTR): on a rendered box turning about its
// vertical axis the pre-image's aspect ratio falls, and every fall of more than tau_rho stores
// a snapshot; OTR-VS stores none.
#include <gtest/gtest.h>

#include <cmath>

#include "OtrTracker.h"
#include "RenderedObject.h"

namespace rgbdbench::preimage {
namespace {

using namespace testing;

constexpr int kFrames = 45;

// 25 deg -> 115 deg of yaw: from the 20 cm face towards the 10 cm one and round the corner.
Eigen::Isometry3f Turn(int i) {
    return PoseAt(-0.05f + 0.002f * i, 0.01f, 0.9f, 25.0f + 2.0f * i, 20.0f);
}

struct TurnRun {
    float first_aspect = 0, last_aspect = 0;
    int present = 0;
    double last_snapshot_count = -1;  // the diagnostic; -1 when not reported
    std::vector<float> snapshot_aspects;
};

TurnRun TrackTheTurn(const std::string& parameters) {
    TurnRun run;
    otr::OtrTracker tracker(parameters);
    const auto box = TexturedBox();
    RenderedView view = Render(box, Turn(0));
    tracker.Init(FrameOf(view, 0), BoxOf(view.mask));
    run.first_aspect = tracker.LastPreimage().aspect_ratio;
    for (int i = 1; i <= kFrames; ++i) {
        view = Render(box, Turn(i));
        const TrackResult r = tracker.Update(FrameOf(view, i));
        run.present += r.present ? 1 : 0;
        for (const auto& [name, value] : r.diagnostics)
            if (name == "snapshot_count") run.last_snapshot_count = value;
    }
    run.last_aspect = tracker.LastPreimage().aspect_ratio;
    for (size_t s = 0; s < tracker.Snapshots().Size(); ++s)
        run.snapshot_aspects.push_back(tracker.Snapshots()[s].aspect);
    return run;
}

TEST(OtrTrackerSnapshots, ATurningBoxStoresSnapshotsOnceItsAspectMovesBeyondTauRho) {
    const TurnRun otr = TrackTheTurn("{}");
    EXPECT_GE(otr.present, kFrames - 2);
    ASSERT_GT(std::abs(otr.last_aspect - otr.first_aspect), 0.2f) << "the turn is too small";
    ASSERT_GE(otr.snapshot_aspects.size(), 1u);
    EXPECT_EQ(otr.last_snapshot_count, static_cast<double>(otr.snapshot_aspects.size()));
    // The first snapshot was stored when rho_t had left rho_0 = the first projection's aspect
    // by more than tau_rho = 0.2, and not much later (the aspect moves ~0.02 per frame).
    EXPECT_GT(std::abs(otr.snapshot_aspects[0] - otr.first_aspect), 0.2f);
    EXPECT_LT(std::abs(otr.snapshot_aspects[0] - otr.first_aspect), 0.3f);
}

TEST(OtrTrackerSnapshots, OtrVsStoresNone) {
    const TurnRun vs = TrackTheTurn(R"({"view_specific": false})");
    EXPECT_TRUE(vs.snapshot_aspects.empty());
    EXPECT_EQ(vs.last_snapshot_count, -1) << "no snapshot diagnostics without view_specific";
}

}  // namespace
}  // namespace rgbdbench::preimage
