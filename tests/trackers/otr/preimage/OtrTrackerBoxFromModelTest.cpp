// box_from_model: while the pre-image's fit passes, the reported box takes the model's size (or
// its box, or the filter's box scaled by the model's change: "shape"), so a box turning from
// its wide face to its narrow one is followed by a box that narrows with it. And the tracker's pre-image follows that turn without spinning about the
// face it first sees head-on.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "OtrTracker.h"
#include "RenderedObject.h"

namespace rgbdbench::preimage {
namespace {

using namespace testing;

// 0 -> 80 deg of yaw at 0.9 m: from the 20 cm face to the 10 cm one.
Eigen::Isometry3f Turn(int i) { return PoseAt(0.0f, 0.01f, 0.9f, 2.0f * i, 15.0f); }

double Iou(const RgbdbenchBox& a, const RgbdbenchBox& b) {
    const double x0 = std::max(a.x, b.x), y0 = std::max(a.y, b.y);
    const double x1 = std::min(a.x + a.w, b.x + b.w), y1 = std::min(a.y + a.h, b.y + b.h);
    const double inter = std::max(0.0, x1 - x0) * std::max(0.0, y1 - y0);
    return inter / (a.w * a.h + b.w * b.h - inter);
}

struct TurnRun {
    double mean_iou_late = 0;     // over the last 15 frames, when the box is narrowest
    double last_width_ratio = 0;  // reported width / true width on the last frame
    // The pre-image's rotation against the true turn (its model frame seen from the mesh's as
    // at Init), degrees: the mean and the largest over the frames.
    double model_angle_mean_deg = 0, model_angle_max_deg = 0;
};

TurnRun TrackTheTurn(const std::string& parameters) {
    constexpr int kFrames = 40, kLate = 15;
    const auto box = TexturedBox();
    otr::OtrTracker tracker(parameters);
    RenderedView view = Render(box, Turn(0));
    tracker.Init(FrameOf(view, 0), BoxOf(view.mask));
    const auto model_pose = [&] { return tracker.GetPreimage()->Model().camera_from_object; };
    const Eigen::Isometry3f mesh_from_model = Turn(0).inverse() * model_pose();
    TurnRun run;
    for (int i = 1; i <= kFrames; ++i) {
        view = Render(box, Turn(i));
        const TrackResult r = tracker.Update(FrameOf(view, i));
        const RgbdbenchBox truth = BoxOf(view.mask);
        if (i > kFrames - kLate) run.mean_iou_late += (r.present ? Iou(r.box, truth) : 0) / kLate;
        if (i == kFrames) run.last_width_ratio = r.present ? r.box.w / truth.w : 0;
        const double angle = AngleDeg(model_pose(), Turn(i) * mesh_from_model);
        run.model_angle_mean_deg += angle / kFrames;
        run.model_angle_max_deg = std::max(run.model_angle_max_deg, angle);
    }
    return run;
}

TEST(OtrTrackerBoxFromModel, TheBoxNarrowsWithATurningTarget) {
    const TurnRun fixed = TrackTheTurn("{}");
    const TurnRun size = TrackTheTurn(R"({"box_from_model": "size"})");
    const TurnRun model = TrackTheTurn(R"({"box_from_model": "box"})");
    const TurnRun shape = TrackTheTurn(R"({"box_from_model": "shape"})");
    // The first box's width stays while the target narrows to about two thirds of it.
    EXPECT_GT(fixed.last_width_ratio, 1.3);
    // The projection follows the turn a little late (the new face joins the model as it is
    // seen), so it is somewhat narrower than the target.
    EXPECT_NEAR(size.last_width_ratio, 0.9, 0.15);
    EXPECT_NEAR(model.last_width_ratio, 0.9, 0.15);
    // "shape": the filter's box narrowed by the projection's change since the first fit
    // (measured 0.93), not the projection's own size.
    EXPECT_NEAR(shape.last_width_ratio, 0.9, 0.15);
    // The model's own box also sits where the target is; the filter's centre lags behind it.
    EXPECT_GT(model.mean_iou_late, fixed.mean_iou_late + 0.1);
    // The tracker's own model, driven by the filter's centre, through the turn. At the start
    // only the front face and a sliver of the top are seen, so the turn about the front face's
    // normal is barely constrained: the degenerate-direction rule (the default) keeps it (0.8
    // degrees at worst), plain LDLT turns the model by 11 degrees within two frames (4.6 on
    // average).
    EXPECT_LT(fixed.model_angle_mean_deg, 1.0);
    EXPECT_LT(fixed.model_angle_max_deg, 2.0);
    const TurnRun plain = TrackTheTurn(R"({"icp_degenerate_eigenvalue_ratio": 0})");
    EXPECT_GT(plain.model_angle_max_deg, 5.0);
}

}  // namespace
}  // namespace rgbdbench::preimage
