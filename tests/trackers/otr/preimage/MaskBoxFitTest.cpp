// The box fitted on a mask for the snapshot aspect: the min-max box, and the authors' greedy
// 'ratio' fit that ignores thin appendages and strays.
#include "preimage/MaskBoxFit.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

namespace rgbdbench::preimage {
namespace {

TEST(MaskBoxFit, AFilledRectangleIsItsOwnBoxBothWays) {
    cv::Mat mask = cv::Mat::zeros(80, 120, CV_8U);
    const cv::Rect r(30, 12, 41, 27);
    mask(r).setTo(255);
    EXPECT_EQ(MinMaxBox(mask), r);
    EXPECT_EQ(RatioFitBox(mask), r);
}

TEST(MaskBoxFit, TheRatioFitDropsAThinAppendageAndAStrayPixel) {
    // A 40x30 body with a one-pixel-high arm 25 px long to its right and a stray pixel above:
    // the min-max box spans them all, the ratio fit shrinks back to the body, so the aspect
    // is the body's 4/3 and not (40 + 25)/(30 + 15).
    cv::Mat mask = cv::Mat::zeros(100, 120, CV_8U);
    const cv::Rect body(20, 40, 40, 30);
    mask(body).setTo(255);
    mask(cv::Rect(60, 55, 25, 1)).setTo(255);
    mask.at<uchar>(25, 30) = 1;  // any non-zero value is target
    EXPECT_EQ(MinMaxBox(mask), cv::Rect(20, 25, 65, 45));
    EXPECT_EQ(RatioFitBox(mask), body);
}

TEST(MaskBoxFit, TheRatioFitIsALocalMaximumOfItsCost) {
    // On a disk (no box fits it exactly) no single one-pixel shrink of the result raises the
    // ratio: the greedy fit stopped where it should.
    cv::Mat mask = cv::Mat::zeros(90, 90, CV_8U);
    cv::circle(mask, cv::Point(45, 40), 20, cv::Scalar(255), -1);
    const cv::Rect fit = RatioFitBox(mask);
    auto ratio = [&](const cv::Rect& b) {
        const double in = cv::countNonZero(mask(b));
        return in / ((b.area() - in) + (cv::countNonZero(mask) - in));
    };
    EXPECT_TRUE(MinMaxBox(mask).contains(fit.tl()));
    EXPECT_LT(fit.area(), MinMaxBox(mask).area());
    EXPECT_GT(ratio(fit), ratio(MinMaxBox(mask)));
    for (const cv::Rect& shrunk : {cv::Rect(fit.x + 1, fit.y, fit.width - 1, fit.height),
                                   cv::Rect(fit.x, fit.y + 1, fit.width, fit.height - 1),
                                   cv::Rect(fit.x, fit.y, fit.width - 1, fit.height),
                                   cv::Rect(fit.x, fit.y, fit.width, fit.height - 1)})
        EXPECT_LE(ratio(shrunk), ratio(fit)) << shrunk;
    EXPECT_NEAR(static_cast<double>(fit.width) / fit.height, 1.0, 0.1) << "a disk is round";
}

TEST(MaskBoxFit, AnEmptyMaskHasNoBox) {
    EXPECT_EQ(RatioFitBox(cv::Mat::zeros(10, 10, CV_8U)), cv::Rect());
    EXPECT_EQ(MinMaxBox(cv::Mat()), cv::Rect());
}

}  // namespace
}  // namespace rgbdbench::preimage
