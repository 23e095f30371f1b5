// A box fitted on a binary mask, for the aspect ratio rho that decides view-specific
// snapshots. The min-max box of a mask is as wide as its farthest stray pixel; the authors'
// 'ratio' fit (utils/fit_bbox_on_mask.m, used on the projection in
// rgbd_plugin_process_frame.m 260-262) starts from it and shrinks one side at a time by one
// pixel, in the order left, top, right, bottom, for as long as one of them raises
//     ratio = mask pixels inside / (background pixels inside + mask pixels outside),
// so a thin appendage or a few strays no longer set the aspect. We count the mask as binary
// (non-zero = target).
#pragma once

#include <opencv2/core.hpp>

namespace rgbdbench::preimage {

// The min-max box of mask's non-zero pixels (CV_8U); empty when there are none.
cv::Rect MinMaxBox(const cv::Mat& mask);

// The greedy 'ratio' fit described above, starting from MinMaxBox(mask); empty when the mask
// is. Each step costs O(1) through an integral image of the min-max box.
cv::Rect RatioFitBox(const cv::Mat& mask);

}  // namespace rgbdbench::preimage
