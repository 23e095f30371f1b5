// Felzenszwalb's HOG (fHOG) as CSR-DCF uses it: the 18 contrast-sensitive orientation channels,
// each the sum of its four block-normalised, truncated values (Felzenszwalb et al., PAMI 2010).
#pragma once

#include <opencv2/core.hpp>
#include <vector>

namespace rgbdbench::otr {

struct FhogOptions {
    int cell_px = 4;          // side of one HOG cell in pixels
    int orientations = 18;    // contrast-sensitive bins over 0..360 degrees
    float truncation = 0.2f;  // clip of each normalised value (Felzenszwalb: 0.2)
};

// image: CV_8UC1 or CV_8UC3 (any channel order; the gradient is the strongest channel's).
// Returns options.orientations CV_32F maps of floor(rows/cell) x floor(cols/cell) cells.
// Throws std::invalid_argument for an empty image, another depth or a cell larger than it.
std::vector<cv::Mat> ComputeFhog(const cv::Mat& image, const FhogOptions& options = {});

}  // namespace rgbdbench::otr
