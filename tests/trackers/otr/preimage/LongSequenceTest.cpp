// Issue 18: a rigid object seen again from views already fused must not grow the model. A rendered
// box turns back and forth over the same views for 640 frames; after each pass the model holds
// about as many surfels as after the first, the pose stays within the fusion test's tolerances,
// and the count never exceeds the documented budget.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "RenderedObject.h"
#include "preimage/ModelProjection.h"
#include "preimage/Preimage.h"

namespace rgbdbench::preimage {
namespace {

using namespace testing;

constexpr int kPassFrames = 80;  // one pass: yaw 20 -> 100 -> 20 degrees, 2 degrees per frame
constexpr int kPasses = 8;       // 640 frames

// A triangle wave in yaw, with a slow sideways drift that also turns back each pass.
Eigen::Isometry3f BackAndForth(int frame) {
    const int k = frame % kPassFrames;
    const float t =
        k < kPassFrames / 2 ? static_cast<float>(k) : static_cast<float>(kPassFrames - k);
    return PoseAt(-0.02f + 0.001f * t, 0.0f, 0.85f, 20.0f + 2.0f * t, 20.0f);
}

cv::Point2f Centroid(const cv::Mat& mask) {
    const cv::Moments m = cv::moments(mask, true);
    return {static_cast<float>(m.m10 / m.m00), static_cast<float>(m.m01 / m.m00)};
}

TEST(LongSequence, TurningBackAndForthKeepsTheModelTheSizeOfTheObject) {
    const auto box = TexturedBox();
    std::mt19937 rng(18);  // the sensor's noise: noiseless views give no duplicates to remove
    const RenderedView first = RenderWithSensorNoise(box, BackAndForth(0), rng);
    Preimage preimage;
    ASSERT_TRUE(preimage.Init(first.rgb, first.depth_mm, Camera(), first.mask, 0));
    const Eigen::Isometry3f mesh_from_model =
        BackAndForth(0).inverse() * preimage.Model().camera_from_object;
    std::vector<size_t> after_pass;
    size_t largest = 0;
    int fitted = 0;
    for (int i = 1; i <= kPasses * kPassFrames; ++i) {
        const RenderedView view = RenderWithSensorNoise(box, BackAndForth(i), rng);
        const PreimageStep step =
            preimage.Track(view.rgb, view.depth_mm, Camera(), view.mask, Centroid(view.mask), i);
        fitted += step.fitted ? 1 : 0;
        const Eigen::Isometry3f truth = BackAndForth(i) * mesh_from_model;
        // 1.2 cm at worst where a face turns edge-on: see SurfelFusionTest's turning box.
        ASSERT_LT(DistanceM(preimage.Model().camera_from_object, truth), 0.015f) << "frame " << i;
        ASSERT_LT(AngleDeg(preimage.Model().camera_from_object, truth), 2.0f) << "frame " << i;
        largest = std::max(largest, preimage.Model().surfels.size());
        if (i % kPassFrames == 0) after_pass.push_back(preimage.Model().surfels.size());
    }
    EXPECT_GE(fitted, kPasses * kPassFrames * 95 / 100);
    ASSERT_EQ(after_pass.size(), static_cast<size_t>(kPasses));
    // The first pass has seen every view: later passes add no more than 20% to it.
    for (int p = 1; p < kPasses; ++p)
        EXPECT_LE(after_pass[p], after_pass[0] * 1.2) << "pass " << p + 1;
    EXPECT_LE(largest, static_cast<size_t>(preimage.Options().pruning.max_surfels));
    preimage.Model().CheckInvariant();

    // The model still is the box: projected at the true pose it reproduces the true mask.
    const int last = kPasses * kPassFrames;
    const RenderedView view = Render(box, BackAndForth(last));
    const ProjectedMask projected =
        ProjectModel(preimage.Model(), BackAndForth(last) * mesh_from_model, Camera(), ImageSize(),
                     preimage.Options().projection);
    EXPECT_GT(MaskIou(projected.mask, view.mask), 0.85);
}

}  // namespace
}  // namespace rgbdbench::preimage
