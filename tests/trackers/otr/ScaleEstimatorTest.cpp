// DSST recovers a known scale change.
#include "core/ScaleEstimator.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "SyntheticImages.h"

namespace rgbdbench::otr {
namespace {

// image magnified by factor about centre.
cv::Mat Rescaled(const cv::Mat& image, cv::Point2f centre, double factor) {
    const cv::Mat m = cv::getRotationMatrix2D(centre, 0.0, factor);
    cv::Mat out;
    cv::warpAffine(image, out, m, image.size(), cv::INTER_LINEAR, cv::BORDER_REFLECT);
    return out;
}

TEST(ScaleEstimator, RecoversAKnownScaleChange) {
    const cv::Mat image = testing::Texture(cv::Size(320, 240), 21, 2.5);
    const cv::Point2f centre(160, 120);
    const cv::Size2f target(64, 80);
    ScaleEstimator dsst;
    dsst.Init(image, centre, target, 1.0f);
    EXPECT_NEAR(dsst.Estimate(image, centre, 1.0f), 1.0f, 1e-6);
    for (double factor : {1.10, 0.90, 1.2}) {
        const float estimate = dsst.Estimate(Rescaled(image, centre, factor), centre, 1.0f);
        // Within one scale step (1.02) of the truth.
        EXPECT_NEAR(estimate / factor, 1.0, 0.021) << "true factor " << factor;
    }
}

TEST(ScaleEstimator, TheAuthorsSquareModelWithAllHogChannelsRecoversAScaleChange) {
    // The reference code's DSST: samples resized to a square of the padded template's side
    // shrunk to the model area (floor(sqrt(512)) = 22 px for a 150 px template), 31 channels.
    const cv::Mat image = testing::Texture(cv::Size(320, 240), 23, 2.5);
    const cv::Point2f centre(160, 120);
    ScaleOptions o;
    o.square_model = o.all_hog_channels = true;
    ScaleEstimator dsst(o);
    dsst.Init(image, centre, cv::Size2f(64, 80), 1.0f, 150.0f);
    EXPECT_EQ(dsst.ModelSize(), cv::Size(22, 22));
    EXPECT_EQ(dsst.Numerator().rows, 31 * 5 * 5) << "31 channels of 5 x 5 cells";
    ScaleEstimator small(o);
    small.Init(image, centre, cv::Size2f(12, 15), 1.0f, 20.0f);
    EXPECT_EQ(small.ModelSize(), cv::Size(20, 20)) << "a template under the area keeps its side";
    for (double factor : {1.10, 0.90, 1.2}) {
        const float estimate = dsst.Estimate(Rescaled(image, centre, factor), centre, 1.0f);
        EXPECT_NEAR(estimate / factor, 1.0, 0.021) << "true factor " << factor;
    }
}

TEST(ScaleEstimator, EstimatesRelativeToTheCurrentScale) {
    const cv::Mat image = testing::Texture(cv::Size(320, 240), 22, 2.5);
    const cv::Point2f centre(150, 110);
    ScaleEstimator dsst;
    dsst.Init(image, centre, cv::Size2f(50, 50), 1.0f);
    // The target is now 1.1 times larger and the tracker already believes 1.1: no change.
    const cv::Mat bigger = Rescaled(image, centre, 1.1);
    EXPECT_NEAR(dsst.Estimate(bigger, centre, 1.1f), 1.0f, 0.021f);
}

TEST(ScaleEstimator, AnUpdateFromTheEstimatesSamplesEqualsOneThatSamplesAgain) {
    const cv::Mat image = testing::Texture(cv::Size(320, 240), 23, 2.5);
    const cv::Point2f centre(160, 120);
    ScaleEstimator reusing, sampling;
    reusing.Init(image, centre, cv::Size2f(60, 70), 1.0f);
    sampling.Init(image, centre, cv::Size2f(60, 70), 1.0f);
    const cv::Mat next = Rescaled(image, centre, 1.06);
    cv::Mat samples;
    EXPECT_FLOAT_EQ(reusing.Estimate(next, centre, 1.0f, &samples),
                    sampling.Estimate(next, centre, 1.0f));
    ASSERT_FALSE(samples.empty());
    reusing.Update(next, centre, 1.0f, &samples);
    sampling.Update(next, centre, 1.0f);
    EXPECT_EQ(cv::norm(reusing.Numerator(), sampling.Numerator(), cv::NORM_INF), 0.0);
    // Samples at another scale are another model.
    ScaleEstimator wrong;
    wrong.Init(image, centre, cv::Size2f(60, 70), 1.0f);
    wrong.Update(next, centre, 1.0f, &samples);
    cv::Mat other;
    wrong.Estimate(next, centre, 1.1f, &other);
    ScaleEstimator again;
    again.Init(image, centre, cv::Size2f(60, 70), 1.0f);
    again.Update(next, centre, 1.0f, &other);
    EXPECT_GT(cv::norm(again.Numerator(), sampling.Numerator(), cv::NORM_INF), 1e-3);
}

}  // namespace
}  // namespace rgbdbench::otr
