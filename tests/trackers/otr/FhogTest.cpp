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

}  // namespace
}  // namespace rgbdbench::otr
