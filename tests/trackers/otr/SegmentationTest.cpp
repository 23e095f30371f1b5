// Colour + depth segmentation: the MRF separates two regions; missing depth is never target.
#include "core/Segmentation.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

namespace rgbdbench::otr {
namespace {

// A 100x100 patch: background colour everywhere, a differently coloured target region, both
// with noise.
struct TwoRegions {
    cv::Mat rgb, depth, truth;  // truth: CV_8U 1 on the target
    cv::Rect2f box;
};

TwoRegions MakeTwoRegions(bool with_depth, int seed) {
    TwoRegions t;
    cv::RNG rng(seed);
    t.rgb.create(100, 100, CV_8UC3);
    t.truth = cv::Mat::zeros(100, 100, CV_8U);
    // The target: an ellipse inside the box, so the box corners are background.
    cv::ellipse(t.truth, cv::Point(50, 50), cv::Size(17, 21), 0, 0, 360, cv::Scalar(1), -1);
    t.box = cv::Rect2f(32, 28, 36, 44);
    for (int y = 0; y < 100; ++y)
        for (int x = 0; x < 100; ++x) {
            const bool target = t.truth.at<uchar>(y, x) != 0;
            const cv::Vec3b base = target ? cv::Vec3b(200, 60, 40) : cv::Vec3b(50, 90, 200);
            cv::Vec3b p;
            for (int c = 0; c < 3; ++c)
                p[c] = cv::saturate_cast<uchar>(base[c] + rng.gaussian(12.0));
            t.rgb.at<cv::Vec3b>(y, x) = p;
        }
    if (with_depth) {
        t.depth = cv::Mat(100, 100, CV_16UC1, cv::Scalar(3000));
        t.depth.setTo(cv::Scalar(1200), t.truth);
    }
    return t;
}

double Fraction(const cv::Mat& mask, const cv::Mat& where) {
    return static_cast<double>(cv::countNonZero(mask & where)) /
           std::max(1, cv::countNonZero(where));
}

TEST(Segmentation, MrfSeparatesATwoRegionImage) {
    const TwoRegions t = MakeTwoRegions(false, 1);
    ColorDepthSegmenter s;
    s.Init(t.rgb, t.depth, t.box);
    const TwoRegions next = MakeTwoRegions(false, 2);  // new noise, same layout
    const SegmentationResult r = s.Segment(next.rgb, next.depth, next.box);
    const cv::Mat target = next.truth != 0, background = next.truth == 0;
    EXPECT_GT(Fraction(r.mask != 0, target), 0.9);
    EXPECT_LT(Fraction(r.mask != 0, background), 0.05);
    EXPECT_GT(r.box_area_ratio, 0.4f);
    EXPECT_LT(r.box_area_ratio, 0.8f);
}

TEST(Segmentation, LocationPriorIsClippedAndPeaksInTheBox) {
    ColorDepthSegmenter s;
    const cv::Mat p = s.LocationPrior(cv::Size(60, 60), cv::Rect2f(20, 20, 20, 20));
    double lo = 0, hi = 0;
    cv::minMaxLoc(p, &lo, &hi);
    EXPECT_FLOAT_EQ(static_cast<float>(lo), 0.5f);
    EXPECT_FLOAT_EQ(static_cast<float>(hi), 0.9f);
    EXPECT_FLOAT_EQ(p.at<float>(30, 30), 0.9f);
    EXPECT_FLOAT_EQ(p.at<float>(2, 2), 0.5f);
}

TEST(Segmentation, DepthPriorExcludesMissingDepth) {
    TwoRegions t = MakeTwoRegions(true, 3);
    ColorDepthSegmenter s;
    s.Init(t.rgb, t.depth, t.box);
    // A hole of missing depth in the middle of the target.
    cv::Mat depth = t.depth.clone();
    const cv::Rect hole(44, 44, 12, 12);
    depth(hole).setTo(0);
    const cv::Mat prior = s.DepthPrior(depth);
    double hole_max = 0;
    cv::minMaxLoc(prior(hole), nullptr, &hole_max);
    EXPECT_EQ(hole_max, 0.0);
    EXPECT_GT(prior.at<float>(35, 50), 0.5f);  // target depth, outside the hole
    EXPECT_LT(prior.at<float>(5, 5), 0.5f);    // background depth
    const SegmentationResult r = s.Segment(t.rgb, depth, t.box);
    EXPECT_EQ(cv::countNonZero(r.mask(hole)), 0);
    EXPECT_GT(Fraction(r.mask != 0, (t.truth != 0) & (depth > 0)), 0.85);
}

TEST(Segmentation, DepthSeparatesRegionsOfTheSameColour) {
    // Same colour everywhere: only depth can tell the target from the background.
    TwoRegions t = MakeTwoRegions(true, 4);
    cv::RNG rng(9);
    for (int y = 0; y < 100; ++y)
        for (int x = 0; x < 100; ++x)
            for (int c = 0; c < 3; ++c)
                t.rgb.at<cv::Vec3b>(y, x)[c] = cv::saturate_cast<uchar>(120 + rng.gaussian(12.0));
    ColorDepthSegmenter s;
    s.Init(t.rgb, t.depth, t.box);
    const SegmentationResult r = s.Segment(t.rgb, t.depth, t.box);
    EXPECT_GT(Fraction(r.mask != 0, t.truth != 0), 0.85);
    EXPECT_LT(Fraction(r.mask != 0, t.truth == 0), 0.05);
}

}  // namespace
}  // namespace rgbdbench::otr
