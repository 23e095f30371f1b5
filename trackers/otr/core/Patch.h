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

// The image rectangle (integer pixels, possibly partly outside the image) ExtractPatch cuts for
// centre_px and region_px.
cv::Rect PatchRect(cv::Point2f centre_px, cv::Size2f region_px);

// The whole pixels a box (fractional, in some image's pixels) touches, clipped to an image of
// image_size; empty when they do not overlap.
cv::Rect BoxPixels(const cv::Rect2f& box, cv::Size image_size);

// The inverse of ExtractPatch for a CV_8U mask of a patch: the mask resized (nearest) back onto
// its rectangle in an image of image_size, zero elsewhere.
cv::Mat PatchMaskToImage(const cv::Mat& patch_mask, cv::Point2f centre_px, cv::Size2f region_px,
                         cv::Size image_size);

}  // namespace rgbdbench::otr
