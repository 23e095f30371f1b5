// fHOG: sizes, and orientation energy where the gradients point.
#include "core/Fhog.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

namespace rgbdbench::otr {
namespace {

TEST(Fhog, OneMapPerOrientationAtCellResolution) {
    const cv::Mat image(50, 42, CV_8UC3, cv::Scalar(10, 20, 30));
    const auto maps = ComputeFhog(image, FhogOptions{});
    ASSERT_EQ(maps.size(), 18u);
    EXPECT_EQ(maps[0].size(), cv::Size(10, 12));
    for (const auto& m : maps) EXPECT_EQ(cv::countNonZero(m), 0);  // flat: no gradient
}

TEST(Fhog, VerticalEdgeFillsTheHorizontalGradientBins) {
    cv::Mat image(40, 40, CV_8UC1, cv::Scalar(0));
    image(cv::Rect(20, 0, 20, 40)).setTo(200);  // dark -> bright along +x: angle 0
    const auto maps = ComputeFhog(image, FhogOptions{});
    const double at0 = cv::sum(maps[0])[0];
    double others = 0;
    for (int o = 2; o < 17; ++o) others += cv::sum(maps[o])[0];
    EXPECT_GT(at0, 0.5);
    EXPECT_LT(others, 0.01 * at0);
    // The opposite edge polarity goes to the opposite (180 degree) bin: contrast-sensitive.
    const auto flipped = ComputeFhog(200 - image, FhogOptions{});
    EXPECT_GT(cv::sum(flipped[9])[0], 0.5);
    EXPECT_LT(cv::sum(flipped[0])[0], 0.01 * at0);
}

TEST(Fhog, ValuesAreTruncatedNormalisedEnergies) {
    cv::Mat image(64, 64, CV_8UC3);
    cv::randu(image, cv::Scalar::all(0), cv::Scalar::all(256));
    for (const auto& m : ComputeFhog(image, FhogOptions{})) {
        double lo = 0, hi = 0;
        cv::minMaxLoc(m, &lo, &hi);
        EXPECT_GE(lo, 0.0);
        EXPECT_LE(hi, 4 * 0.5 * 0.2 + 1e-6);  // four truncated values, halved
    }
}

TEST(Fhog, AllThirtyOneChannelsExtendTheSensitiveOnesExactly) {
    // Felzenszwalb's 31 features: the first 18 are the sensitive ones unchanged; an insensitive
    // channel is at least either of its two sensitive bins (their sum is normalised); and the
    // four texture channels sum to 0.2357 x 2 x the sensitive channels' sum (each sensitive
    // value is 0.5 x the sum of its four truncated normalisations, each texture one 0.2357 x
    // one normalisation's sum over the 18 bins).
    cv::Mat image(64, 56, CV_8UC3);
    cv::randu(image, cv::Scalar::all(0), cv::Scalar::all(255));
    cv::GaussianBlur(image, image, cv::Size(5, 5), 1.5);
    FhogOptions full;
    full.insensitive_and_texture = true;
    const auto sensitive = ComputeFhog(image, FhogOptions{});
    const auto all = ComputeFhog(image, full);
    ASSERT_EQ(all.size(), 31u);
    for (int o = 0; o < 18; ++o) EXPECT_EQ(cv::norm(all[o], sensitive[o], cv::NORM_INF), 0) << o;
    double sensitive_sum = 0, texture_sum = 0;
    for (int o = 0; o < 18; ++o) sensitive_sum += cv::sum(sensitive[o])[0];
    for (int j = 27; j < 31; ++j) texture_sum += cv::sum(all[j])[0];
    EXPECT_NEAR(texture_sum, 0.2357 * 2 * sensitive_sum, 1e-4 * texture_sum);
    for (int o = 0; o < 9; ++o) {
        cv::Mat below = (all[18 + o] + 1e-6f) < cv::max(all[o], all[o + 9]);
        EXPECT_EQ(cv::countNonZero(below), 0) << o;
    }
    // A single edge polarity: the insensitive bin equals the sensitive one it comes from.
    cv::Mat edge(40, 40, CV_8UC1, cv::Scalar(0));
    edge(cv::Rect(20, 0, 20, 40)).setTo(200);
    const auto e = ComputeFhog(edge, full);
    EXPECT_GT(cv::sum(e[18])[0], 0.5);
    EXPECT_LT(cv::norm(e[18], e[0], cv::NORM_INF), 1e-6);
}

}  // namespace
}  // namespace rgbdbench::otr
