// depth_fg_follows_motion (the default): a box that comes at the camera fast, from 2.2 m to
// 0.7 m over a floor that has every depth from 0.6 to 2.5 m, then goes back, stays tracked.
// The foreground depth histogram, learnt at 0.15 a frame, would stay behind a target nearing
// by 100 mm a frame: its mask collapses and the target reads as its own occluder (the brisk
// suite's box_depth_scale, docs/results.md, "Off the renderings the defaults were chosen on").
#include <gtest/gtest.h>

#include <algorithm>

#include "OtrTracker.h"
#include "RenderedObject.h"

namespace rgbdbench::preimage {
namespace {

using namespace testing;

constexpr int kFrames = 32;  // 15 frames in, 2 still, 15 back out

float DistanceAt(int i) {
    const float near = 0.7f, far = 2.2f, step = (far - near) / 15;
    if (i <= 15) return far - step * i;
    if (i <= 17) return near;
    return near + step * (i - 17);
}

double Iou(const RgbdbenchBox& a, const RgbdbenchBox& b) {
    const double x0 = std::max(a.x, b.x), y0 = std::max(a.y, b.y);
    const double x1 = std::min(a.x + a.w, b.x + b.w), y1 = std::min(a.y + a.h, b.y + b.h);
    const double inter = std::max(0.0, x1 - x0) * std::max(0.0, y1 - y0);
    return inter / (a.w * a.h + b.w * b.h - inter);
}

// The background's depth as a floor seen from above: 0.6 m at the image's bottom row to 2.5 m
// at its top, so that whatever depth the target comes to, the background has it too (as the
// suite's table and floor do).
RenderedView OnAFloor(RenderedView v) {
    for (int y = 0; y < v.depth_mm.rows; ++y) {
        const auto floor_mm = static_cast<uint16_t>(2500 - 1900.0 * y / (v.depth_mm.rows - 1));
        for (int x = 0; x < v.depth_mm.cols; ++x)
            if (v.mask.at<uchar>(y, x) == 0) v.depth_mm.at<uint16_t>(y, x) = floor_mm;
    }
    return v;
}

// Frames tracked at IoU >= 0.5 out of kFrames.
int FramesTracked(const std::string& parameters) {
    const auto box = TexturedBox();
    otr::OtrTracker tracker(parameters);
    RenderedView view = OnAFloor(Render(box, PoseAt(0.0f, 0.0f, DistanceAt(0), 10.0f, 10.0f)));
    tracker.Init(FrameOf(view, 0), BoxOf(view.mask));
    int tracked = 0;
    for (int i = 1; i <= kFrames; ++i) {
        view = OnAFloor(Render(box, PoseAt(0.0f, 0.0f, DistanceAt(i), 10.0f, 10.0f)));
        const TrackResult r = tracker.Update(FrameOf(view, i));
        if (r.present && Iou(r.box, BoxOf(view.mask)) >= 0.5) ++tracked;
    }
    return tracked;
}

TEST(OtrTrackerApproach, ATargetComingAtTheCameraFastStaysTracked) {
    for (const char* variant : {R"({"preimage": false, "view_specific": false})", "{}"}) {
        EXPECT_GE(FramesTracked(variant), kFrames - 2) << variant;
        std::string old = variant;
        old.insert(old.size() - 1,
                   std::string(old.size() > 2 ? ", " : "") + "\"depth_fg_follows_motion\": false");
        // Measured: 32 of 32 frames followed, 7 of 32 without, in both variants.
        EXPECT_LE(FramesTracked(old), kFrames / 2) << old;
    }
}

}  // namespace
}  // namespace rgbdbench::preimage
