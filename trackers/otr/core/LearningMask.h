// The filter's learning mask: which cells of the filter grid the constrained filter may use
// (CSR-DCF's spatial reliability map), from the segmentation or the pre-image's projection.
#pragma once

#include <opencv2/core.hpp>

namespace rgbdbench::otr {

struct LearningMaskOptions {
    bool use_segmentation = true;  // false: the box is the learning mask (without projection)
    float min_area_ratio = 0.05f;  // a mask with fewer cells than this x the box's: the box
    // The defaults below are the authors' rules, adopted after measuring them against ours on
    // three seeds of the rendered suite and on bag1 (docs/otr-vs-reference.md, section 1).
    // true: the projection is cut to the box (ours); false: all of it in the patch, as the
    // authors' code (their segmentation mask is cut to the box, and so is ours).
    bool clip_projection_to_box = false;
    // To the filter grid: kArea, a cell is target when over half of it is (ours); kNearest,
    // the pixel at the cell's centre (the authors' imresize 'nearest').
    enum Resampling { kArea = 0, kNearest = 1 };
    int resampling = kNearest;
    // Dilation on the filter grid by a disk of this radius, cells (1: the 3x3 cross, MATLAB's
    // strel('disk', 1), the authors'); 0: none (ours). Not applied to the box fallback.
    int dilation_cells = 1;
};

// The learning mask on a grid of map_size cells (CV_32F, 1 = learn, 0 = not) for a patch of
// patch_size pixels: box is the target's box in the patch (px); segmentation and projection
// are CV_8U masks of the patch (non-zero = target), either may be empty. The projection, when
// given, is used instead of the segmentation. Falls back to the box's cells when there is
// neither mask (or use_segmentation is off and there is no projection), or when the mask has
// fewer than min_area_ratio of the box's cells.
cv::Mat LearningMask(cv::Size patch_size, cv::Size map_size, const cv::Rect2f& box,
                     const cv::Mat& segmentation, const cv::Mat& projection,
                     const LearningMaskOptions& options);

}  // namespace rgbdbench::otr
