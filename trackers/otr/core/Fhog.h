// Felzenszwalb's HOG (fHOG) as CSR-DCF uses it: the 18 contrast-sensitive orientation channels,
// each the sum of its four block-normalised, truncated values (Felzenszwalb et al., PAMI 2010).
// With insensitive_and_texture, all 31 of Felzenszwalb's features, as DSST and the OTR
// reference code take them from Dollar's fhog (utils/get_scale_subwindow.m): then also the 9
// contrast-insensitive channels (opposite bins summed before normalising, 0.5 x the sum over the
// four normalisations) and 4 texture channels (for each normalisation, 0.2357 x the sum of the
// 18 truncated sensitive values).
#pragma once

#include <opencv2/core.hpp>
#include <vector>

namespace rgbdbench::otr {

struct FhogOptions {
    int cell_px = 4;                       // side of one HOG cell in pixels
    int orientations = 18;                 // contrast-sensitive bins over 0..360 degrees
    float truncation = 0.2f;               // clip of each normalised value (Felzenszwalb: 0.2)
    bool insensitive_and_texture = false;  // orientations + orientations / 2 + 4 channels
};

// image: CV_8UC1 or CV_8UC3 (any channel order; the gradient is the strongest channel's).
// Returns options.orientations (with insensitive_and_texture: 1.5 x orientations + 4) CV_32F maps of floor(rows/cell) x floor(cols/cell) cells.
// Throws std::invalid_argument for an empty image, another depth or a cell larger than it.
std::vector<cv::Mat> ComputeFhog(const cv::Mat& image, const FhogOptions& options = {});

}  // namespace rgbdbench::otr
