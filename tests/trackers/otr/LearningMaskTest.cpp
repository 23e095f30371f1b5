// The learning mask on the filter grid: what is cut to the box, how the patch is resampled
// to cells, the dilation, and when the box stands in for a mask. A 40x40 px patch on a 10x10
// grid (4 px cells); the box covers cells 3..6 in x and y (px 12..28).
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "core/LearningMask.h"

namespace rgbdbench::otr {
namespace {

const cv::Size kPatch(40, 40), kGrid(10, 10);
const cv::Rect2f kBox(12, 12, 16, 16);

cv::Mat Cells(const cv::Mat& grid) {  // CV_32F 0/1 -> CV_8U 0/1 for comparisons
    cv::Mat c;
    grid.convertTo(c, CV_8U);
    return c;
}

// Each test switches on what it looks at, from the plainest mask: cut to the box, area
// resampling, no dilation (the defaults are the authors' rules: LearningMask.h).
LearningMaskOptions Plain() {
    LearningMaskOptions o;
    o.clip_projection_to_box = true;
    o.resampling = LearningMaskOptions::kArea;
    o.dilation_cells = 0;
    return o;
}

cv::Mat Filled(cv::Rect px) {
    cv::Mat m = cv::Mat::zeros(kPatch, CV_8U);
    m(px).setTo(255);
    return m;
}

TEST(LearningMask, TheProjectionIsCutToTheBoxUnlessAskedNotTo) {
    const cv::Mat projection = Filled(cv::Rect(12, 4, 16, 32));  // cells y 1..8, taller than box
    LearningMaskOptions o = Plain();
    const cv::Mat clipped = Cells(LearningMask(kPatch, kGrid, kBox, cv::Mat(), projection, o));
    EXPECT_EQ(cv::countNonZero(clipped), 16);
    EXPECT_EQ(cv::countNonZero(clipped(cv::Rect(3, 3, 4, 4))), 16);
    o.clip_projection_to_box = false;
    const cv::Mat whole = Cells(LearningMask(kPatch, kGrid, kBox, cv::Mat(), projection, o));
    EXPECT_EQ(cv::countNonZero(whole), 32);
    EXPECT_EQ(cv::countNonZero(whole(cv::Rect(3, 1, 4, 8))), 32);
    // The segmentation is cut to the box either way (as in the authors' code).
    const cv::Mat seg = Cells(LearningMask(kPatch, kGrid, kBox, projection, cv::Mat(), o));
    EXPECT_EQ(cv::countNonZero(seg), 16);
}

TEST(LearningMask, AreaNeedsOverHalfTheCellNearestTakesItsCentrePixel) {
    // One pixel near the centre of every box cell: 1/16 of each cell.
    cv::Mat dots = cv::Mat::zeros(kPatch, CV_8U);
    for (int y = 12; y < 28; y += 4)
        for (int x = 12; x < 28; x += 4) dots.at<uchar>(y + 2, x + 2) = 255;
    LearningMaskOptions o = Plain();
    o.min_area_ratio = 0;  // no fallback: see the resampling alone
    EXPECT_EQ(cv::countNonZero(LearningMask(kPatch, kGrid, kBox, dots, cv::Mat(), o)), 0);
    o.resampling = LearningMaskOptions::kNearest;
    const cv::Mat nearest = Cells(LearningMask(kPatch, kGrid, kBox, dots, cv::Mat(), o));
    EXPECT_EQ(cv::countNonZero(nearest), 16);
    EXPECT_EQ(cv::countNonZero(nearest(cv::Rect(3, 3, 4, 4))), 16);
    // Three quarters of each cell but not its centre pixel: area keeps it, nearest does not.
    cv::Mat ring = Filled(cv::Rect(12, 12, 16, 16));
    for (int y = 12; y < 28; y += 4)
        for (int x = 12; x < 28; x += 4) ring(cv::Rect(x + 2, y + 2, 2, 2)).setTo(0);
    o.resampling = LearningMaskOptions::kArea;
    EXPECT_EQ(cv::countNonZero(LearningMask(kPatch, kGrid, kBox, ring, cv::Mat(), o)), 16);
    o.resampling = LearningMaskOptions::kNearest;
    EXPECT_EQ(cv::countNonZero(LearningMask(kPatch, kGrid, kBox, ring, cv::Mat(), o)), 0);
}

TEST(LearningMask, DilationByOneCellIsTheCrossOfMatlabsDiskOne) {
    const cv::Mat seg = Filled(cv::Rect(12, 12, 16, 16));  // the box's 4x4 cells
    LearningMaskOptions o = Plain();
    o.dilation_cells = 1;
    const cv::Mat d = Cells(LearningMask(kPatch, kGrid, kBox, seg, cv::Mat(), o));
    // 4x4 grown by one cell on each side, without the four diagonal corners.
    EXPECT_EQ(cv::countNonZero(d), 16 + 4 * 4);
    EXPECT_EQ(cv::countNonZero(d(cv::Rect(2, 3, 6, 4))), 24);
    EXPECT_EQ(cv::countNonZero(d(cv::Rect(3, 2, 4, 6))), 24);
    for (const cv::Point corner :
         {cv::Point(2, 2), cv::Point(7, 2), cv::Point(2, 7), cv::Point(7, 7)})
        EXPECT_EQ(d.at<uchar>(corner), 0) << corner;
    // The box fallback is never dilated.
    const cv::Mat tiny = Filled(cv::Rect(12, 12, 4, 4));  // 1 of the box's 16 cells
    o.min_area_ratio = 0.1f;                              // 1/16 < 0.1: the box
    const cv::Mat fallback = Cells(LearningMask(kPatch, kGrid, kBox, tiny, cv::Mat(), o));
    EXPECT_EQ(cv::countNonZero(fallback), 16);
    EXPECT_EQ(cv::countNonZero(fallback(cv::Rect(3, 3, 4, 4))), 16);
}

TEST(LearningMask, TheBoxStandsInWithoutAMask) {
    LearningMaskOptions o = Plain();
    const cv::Mat none = Cells(LearningMask(kPatch, kGrid, kBox, cv::Mat(), cv::Mat(), o));
    EXPECT_EQ(cv::countNonZero(none), 16);
    EXPECT_EQ(cv::countNonZero(none(cv::Rect(3, 3, 4, 4))), 16);
    // Segmentation switched off: the box, but a projection is still used.
    o.use_segmentation = false;
    const cv::Mat half = Filled(cv::Rect(12, 12, 8, 16));
    EXPECT_EQ(cv::countNonZero(LearningMask(kPatch, kGrid, kBox, half, cv::Mat(), o)), 16);
    EXPECT_EQ(cv::countNonZero(LearningMask(kPatch, kGrid, kBox, cv::Mat(), half, o)), 8);
    // A mask of another size than the patch is a programming error, not a silent crop.
    EXPECT_THROW(LearningMask(kPatch, kGrid, kBox, cv::Mat(), cv::Mat::zeros(20, 20, CV_8U), o),
                 cv::Exception);
}

}  // namespace
}  // namespace rgbdbench::otr
