// DSST recovers a known scale change.
#include "core/ScaleEstimator.h"

#include <gtest/gtest.h>

#include <initializer_list>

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

// Each factor, applied to image about centre, is read back within one scale step (1.02).
void ExpectRecovers(const ScaleEstimator& dsst, const cv::Mat& image, cv::Point2f centre,
                    std::initializer_list<double> factors) {
    for (double factor : factors) {
        const float estimate = dsst.Estimate(Rescaled(image, centre, factor), centre, 1.0f);
        EXPECT_NEAR(estimate / factor, 1.0, 0.021) << "true factor " << factor;
    }
}

TEST(ScaleEstimator, RecoversAKnownScaleChange) {
    const cv::Mat image = testing::Texture(cv::Size(320, 240), 21, 2.5);
    const cv::Point2f centre(160, 120);
    const cv::Size2f target(64, 80);
    ScaleEstimator dsst;
    dsst.Init(image, centre, target, 1.0f);
    EXPECT_NEAR(dsst.Estimate(image, centre, 1.0f), 1.0f, 1e-6);
    ExpectRecovers(dsst, image, centre, {1.10, 0.90, 1.2});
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
    ExpectRecovers(dsst, image, centre, {1.10, 0.90, 1.2});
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

TEST(ScaleEstimator, OpenCvsInteriorCellsAndBilinearSamplesRecoverAScaleChange) {
    // After OpenCV's CSRT: its fHOG leaves the outer ring of cells zero (but for a truncation
    // channel), and it resizes bilinearly.
    // A 64 x 80 target at 512 px^2 is a 20 x 25 px model, 5 x 6 cells, 3 x 4 of them inside.
    const cv::Mat image = testing::Texture(cv::Size(320, 240), 24, 2.5);
    const cv::Point2f centre(160, 120);
    ScaleOptions o;
    o.interior_cells = o.linear_resampling = true;
    ScaleEstimator dsst(o);
    dsst.Init(image, centre, cv::Size2f(64, 80), 1.0f);
    EXPECT_EQ(dsst.ModelSize(), cv::Size(20, 25));
    EXPECT_EQ(dsst.Numerator().rows, 18 * 3 * 4) << "18 channels of the 3 x 4 interior cells";
    // The changes of a tracked frame. Fewer cells see a narrower range at once: this texture's
    // 1.2 reads as 1.0 with the interior cells (1.195 with every cell).
    ExpectRecovers(dsst, image, centre, {1.06, 0.94, 1.1, 0.9});
    // A model of 2 x 2 cells has no interior: every cell is kept.
    ScaleEstimator tiny(o);
    tiny.Init(image, centre, cv::Size2f(9, 9), 1.0f);
    EXPECT_EQ(tiny.ModelSize(), cv::Size(9, 9));
    EXPECT_EQ(tiny.Numerator().rows, 18 * 2 * 2);
}

TEST(ScaleEstimator, BilinearSamplesDifferOnlyWhereASampleShrinksMoreThanTwice) {
    const cv::Mat image = testing::Texture(cv::Size(320, 240), 27, 2.5);
    const cv::Point2f centre(160, 120);
    ScaleOptions linear;
    linear.linear_resampling = true;
    // 64 x 80 px to a 20 x 25 px model: every sample shrinks by more than 2, where the default
    // averages by area.
    ScaleEstimator by_area, bilinear(linear);
    by_area.Init(image, centre, cv::Size2f(64, 80), 1.0f);
    bilinear.Init(image, centre, cv::Size2f(64, 80), 1.0f);
    EXPECT_GT(cv::norm(by_area.Numerator(), bilinear.Numerator(), cv::NORM_INF), 0.1);
    // 24 x 28 px to a 20 x 24 px model: the largest of the 33 samples (1.02^16 = 1.37 times the
    // box) shrinks 1.6 times, so both resize bilinearly and learn the same model.
    ScaleEstimator small_by_area, small_bilinear(linear);
    small_by_area.Init(image, centre, cv::Size2f(24, 28), 1.0f);
    small_bilinear.Init(image, centre, cv::Size2f(24, 28), 1.0f);
    EXPECT_EQ(small_by_area.ModelSize(), cv::Size(20, 24));
    EXPECT_EQ(cv::norm(small_by_area.Numerator(), small_bilinear.Numerator(), cv::NORM_INF), 0.0);
}

}  // namespace
}  // namespace rgbdbench::otr
