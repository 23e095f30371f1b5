// The per-frame step's restart rules: a model that keeps failing while the target's data has
// outgrown it (a target first seen small and far), or while its projection no longer agrees with
// the segmentation (a lost model), is started again from the frame. And the medians of the
// prediction's depths.
#include "preimage/Preimage.h"

#include <gtest/gtest.h>

#include <cmath>
#include <utility>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "RenderedObject.h"

namespace rgbdbench::preimage {
namespace {

using namespace testing;

cv::Point2f Centroid(const cv::Mat& mask) {
    const cv::Moments m = cv::moments(mask, true);
    return {static_cast<float>(m.m10 / m.m00), static_cast<float>(m.m01 / m.m00)};
}

// A small far box as the model; then a large near ball as the data, frame after frame.
int FirstRestart(Preimage& preimage, int frames) {
    const RenderedView far_box = Render(TexturedBox(), PoseAt(0, 0, 1.6f, 30, 20));
    EXPECT_TRUE(preimage.Init(far_box.rgb, far_box.depth_mm, Camera(), far_box.mask, 0));
    const RenderedView ball = Render(TexturedSphere(0.12f), PoseAt(0, 0, 0.6f, 0, 0));
    EXPECT_GT(cv::countNonZero(ball.mask), 2 * static_cast<int>(preimage.Model().surfels.size()));
    for (int i = 1; i <= frames; ++i) {
        const PreimageStep step =
            preimage.Track(ball.rgb, ball.depth_mm, Camera(), ball.mask, Centroid(ball.mask), i);
        EXPECT_FALSE(step.fitted) << "frame " << i;
        if (step.restarted) return i;
    }
    return -1;
}

TEST(Preimage, RestartsAfterConsecutiveFailuresWhenTheDataOutgrowsTheModel) {
    PreimageOptions options;
    options.restart_after_failures = 4;
    Preimage preimage(options);
    EXPECT_EQ(FirstRestart(preimage, 6), 4);
    // The new model is the ball's: the next frame of it fits.
    const RenderedView ball = Render(TexturedSphere(0.12f), PoseAt(0, 0, 0.6f, 0, 0));
    const PreimageStep next =
        preimage.Track(ball.rgb, ball.depth_mm, Camera(), ball.mask, Centroid(ball.mask), 5);
    EXPECT_TRUE(next.fitted);
    EXPECT_TRUE(next.mask_usable);
}

TEST(Preimage, NeverRestartsWhenTheRuleIsOff) {
    PreimageOptions options;
    options.restart_after_failures = 0;
    Preimage preimage(options);
    EXPECT_EQ(FirstRestart(preimage, 6), -1);
}

TEST(Preimage, NoRestartWhileTheDataHasNotOutgrownTheModelByTheRatio) {
    PreimageOptions options;
    options.restart_after_failures = 4;
    options.restart_min_pixels_per_surfel = 1e6f;      // the ball never has that many pixels
    options.restart_below_segmentation_agreement = 0;  // the outgrown rule alone
    Preimage preimage(options);
    EXPECT_EQ(FirstRestart(preimage, 6), -1);
}

// A small ball as the model, then a large near box as the data: the ball's projection covers a
// small part of the box's segmentation, the fits fail, and the outgrown rule is off.
int FirstLostRestart(Preimage& preimage, int frames) {
    const RenderedView ball = Render(TexturedSphere(0.05f), PoseAt(0, 0, 1.2f, 0, 0));
    EXPECT_TRUE(preimage.Init(ball.rgb, ball.depth_mm, Camera(), ball.mask, 0));
    const RenderedView box = Render(TexturedBox(), PoseAt(0, 0, 0.7f, 30, 20));
    for (int i = 1; i <= frames; ++i) {
        const PreimageStep step =
            preimage.Track(box.rgb, box.depth_mm, Camera(), box.mask, Centroid(box.mask), i);
        EXPECT_FALSE(step.fitted) << "frame " << i;
        if (step.restarted) return i;
        EXPECT_LT(step.segmentation_agreement, 0.5f) << "frame " << i;
    }
    return -1;
}

TEST(Preimage, RestartsALostModelThatNoLongerAgreesWithTheSegmentation) {
    PreimageOptions options;
    options.restart_after_failures = 4;
    options.restart_min_pixels_per_surfel = 1e6f;  // never outgrown
    options.restart_below_segmentation_agreement = 0.5f;
    Preimage preimage(options);
    EXPECT_EQ(FirstLostRestart(preimage, 6), 4);
    // The new model is the box's: the next frame of it fits and agrees.
    const RenderedView box = Render(TexturedBox(), PoseAt(0, 0, 0.7f, 30, 20));
    const PreimageStep next =
        preimage.Track(box.rgb, box.depth_mm, Camera(), box.mask, Centroid(box.mask), 5);
    EXPECT_TRUE(next.fitted);
    EXPECT_GT(next.segmentation_agreement, 0.8f);
}

TEST(Preimage, KeepsALostModelWhenTheAgreementRuleIsOff) {
    PreimageOptions options;
    options.restart_after_failures = 4;
    options.restart_min_pixels_per_surfel = 1e6f;
    options.restart_below_segmentation_agreement = 0;
    Preimage preimage(options);
    EXPECT_EQ(FirstLostRestart(preimage, 6), -1);
}

TEST(PredictionMedians, ThePlainMedianIsTheMiddleElementInOrder) {
    std::vector<std::pair<float, double>> v = {{3, 1}, {1, 1}, {4, 1}, {2, 1}};
    EXPECT_EQ(PlainMedian(v), 3.0f);  // index n / 2 of 1, 2, 3, 4
    v = {{5, 9}};
    EXPECT_EQ(PlainMedian(v), 5.0f);
    v.clear();
    EXPECT_EQ(PlainMedian(v), 0.0f);
}

TEST(PredictionMedians, TheWeightedMedianIsWhereTheRunningWeightReachesHalf) {
    // Ordered 1, 2, 3 with weights 1, 1, 10: half of 12 is reached only at 3.
    std::vector<std::pair<float, double>> v = {{2, 1}, {3, 10}, {1, 1}};
    EXPECT_EQ(WeightedMedian(v), 3.0f);
    // Weights 10, 1, 1: at 1 already.
    v = {{3, 1}, {1, 10}, {2, 1}};
    EXPECT_EQ(WeightedMedian(v), 1.0f);
    // Exactly half at 2 (1 + 1 of 4): the first element where it is reached.
    v = {{4, 1}, {2, 1}, {3, 1}, {1, 1}};
    EXPECT_EQ(WeightedMedian(v), 2.0f);
    // Ties and a single element.
    v = {{7, 1}, {7, 1}, {1, 1}, {7, 1}, {1, 1}};
    EXPECT_EQ(WeightedMedian(v), 7.0f);
    v = {{5, 0.3}};
    EXPECT_EQ(WeightedMedian(v), 5.0f);
    // Many: the weights of a uniform ramp put half of the weight at 1/sqrt(2) of the way.
    std::vector<std::pair<float, double>> ramp;
    for (int i = 999; i >= 0; --i) ramp.emplace_back(static_cast<float>(i), i + 0.5);
    EXPECT_NEAR(WeightedMedian(ramp), 1000.0 / std::sqrt(2.0), 1.0);
}

TEST(Preimage, RefusesDepthAndMasksOfTheWrongKind) {
    const RenderedView view = Render(TexturedBox(), PoseAt(0, 0, 1.2f, 30, 20));
    Preimage preimage;
    cv::Mat depth8;
    view.depth_mm.convertTo(depth8, CV_8U);
    EXPECT_THROW(preimage.Init(view.rgb, depth8, Camera(), view.mask, 0), std::invalid_argument);
    cv::Mat small_mask;
    cv::resize(view.mask, small_mask, cv::Size(), 0.5, 0.5, cv::INTER_NEAREST);
    EXPECT_THROW(preimage.Init(view.rgb, view.depth_mm, Camera(), small_mask, 0),
                 std::invalid_argument);
    ASSERT_TRUE(preimage.Init(view.rgb, view.depth_mm, Camera(), view.mask, 0));
    EXPECT_THROW(preimage.Track(view.rgb, view.depth_mm, Camera(), small_mask, {0, 0}, 1),
                 std::invalid_argument);
}

}  // namespace
}  // namespace rgbdbench::preimage
