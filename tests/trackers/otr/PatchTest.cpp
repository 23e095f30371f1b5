// Cutting a region (possibly partly outside the image) and pasting a patch mask back: the two are
// inverses on the region's pixels, and nothing outside the region is touched.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "core/Patch.h"

namespace rgbdbench::otr {
namespace {

TEST(Patch, MaskPastedBackIsTheCutRegionOfTheImage) {
    cv::Mat image = cv::Mat::zeros(80, 100, CV_8U);
    cv::rectangle(image, cv::Rect(0, 40, 25, 20), cv::Scalar(255), cv::FILLED);
    cv::rectangle(image, cv::Rect(60, 5, 20, 20), cv::Scalar(255),
                  cv::FILLED);         // outside the region
    const cv::Point2f centre(10, 50);  // the region sticks out of the image on the left
    const cv::Size2f region(40, 30);
    const cv::Rect rect = PatchRect(centre, region);
    EXPECT_EQ(rect, cv::Rect(-10, 35, 40, 30));

    const cv::Mat patch = ExtractPatch(image, centre, region, cv::Size(40, 30), PatchBorder::kZero);
    const cv::Mat back = PatchMaskToImage(patch, centre, region, image.size());
    ASSERT_EQ(back.size(), image.size());
    const cv::Rect inside = rect & cv::Rect(0, 0, image.cols, image.rows);
    EXPECT_EQ(cv::countNonZero(back(inside) != image(inside)), 0);
    EXPECT_EQ(cv::countNonZero(back), cv::countNonZero(image(inside)));  // nothing elsewhere

    // Entirely outside: an empty image.
    EXPECT_EQ(
        cv::countNonZero(PatchMaskToImage(patch, cv::Point2f(-100, -100), region, image.size())),
        0);
}

}  // namespace
}  // namespace rgbdbench::otr
