// Cutting a (possibly partly outside) image region and resizing it: the one place where the
// tracker goes from image pixels to template pixels.
#pragma once

#include <opencv2/core.hpp>

namespace rgbdbench::otr {

enum class PatchBorder {
    kReplicate,  // colour: repeat the edge pixels
    kZero,       // depth: outside the image is "no measurement"
};

// The region of size region_px centred at centre_px, resized to out_size. Colour patches are
// resized with linear interpolation, kZero (depth) patches with nearest neighbour so that
// missing depth never blends into valid depth.
cv::Mat ExtractPatch(const cv::Mat& image, cv::Point2f centre_px, cv::Size2f region_px,
                     cv::Size out_size, PatchBorder border = PatchBorder::kReplicate);

}  // namespace rgbdbench::otr
