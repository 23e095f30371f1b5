#include "core/LearningMask.h"

#include <algorithm>
#include <opencv2/imgproc.hpp>

#include "core/Patch.h"

namespace rgbdbench::otr {

namespace {

// MATLAB's imresize(mask, size, 'nearest'): cell (r, c) takes the pixel
// (floor((r + 0.5) H / h), floor((c + 0.5) W / w)), 0-based (its 1-based u = x / s + (1 - 1 / s)
// / 2, rounded half up). OpenCV's INTER_NEAREST_EXACT rounds half down, one pixel off.
cv::Mat NearestLikeMatlab(const cv::Mat& mask, cv::Size map_size) {
    cv::Mat small(map_size, mask.type());
    for (int r = 0; r < map_size.height; ++r) {
        const int y =
            std::min(mask.rows - 1, static_cast<int>((r + 0.5) * mask.rows / map_size.height));
        for (int c = 0; c < map_size.width; ++c) {
            const int x =
                std::min(mask.cols - 1, static_cast<int>((c + 0.5) * mask.cols / map_size.width));
            small.at<float>(r, c) = mask.at<float>(y, x);
        }
    }
    return small;
}

// A 0/1 CV_32F mask of the patch to the grid, 0/1 again.
cv::Mat ToGrid(const cv::Mat& mask, cv::Size map_size, int resampling) {
    cv::Mat small;
    if (resampling == LearningMaskOptions::kNearest) small = NearestLikeMatlab(mask, map_size);
    else cv::resize(mask, small, map_size, 0, 0, cv::INTER_AREA);
    small = small > 0.5f;
    small.convertTo(small, CV_32F, 1.0 / 255.0);
    return small;
}

}  // namespace

cv::Mat LearningMask(cv::Size patch_size, cv::Size map_size, const cv::Rect2f& box,
                     const cv::Mat& segmentation, const cv::Mat& projection,
                     const LearningMaskOptions& options) {
    // The box on the grid is always resampled by area: it is the fallback, and the area
    // test's reference.
    cv::Mat box_mask = cv::Mat::zeros(patch_size, CV_32F);
    box_mask(BoxPixels(box, patch_size)).setTo(1.0f);
    const cv::Mat box_small = ToGrid(box_mask, map_size, LearningMaskOptions::kArea);
    if (projection.empty() && (segmentation.empty() || !options.use_segmentation)) return box_small;
    CV_Assert((projection.empty() || projection.size() == patch_size) &&
              (segmentation.empty() || segmentation.size() == patch_size));
    cv::Mat m;
    if (!projection.empty()) {
        cv::Mat(projection != 0).convertTo(m, CV_32F, 1.0 / 255.0);
        if (options.clip_projection_to_box) m = m.mul(box_mask);
    } else {
        cv::Mat(segmentation != 0).convertTo(m, CV_32F, 1.0 / 255.0);
        m = m.mul(box_mask);
    }
    cv::Mat mask_small = ToGrid(m, map_size, options.resampling);
    const double box_cells = std::max(1.0, cv::sum(box_small)[0]);
    if (cv::sum(mask_small)[0] < options.min_area_ratio * box_cells) return box_small;
    if (options.dilation_cells > 0) {
        const int side = 2 * options.dilation_cells + 1;
        cv::dilate(mask_small, mask_small,
                   cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(side, side)));
    }
    return mask_small;
}

}  // namespace rgbdbench::otr
