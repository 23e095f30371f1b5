// The DCF's feature channels on one image patch: fHOG, colour names, gray and, optionally,
// depth, all at the resolution of HOG cells (CSR-DCF: 18 + 10 + 1 channels).
#pragma once

#include <memory>
#include <opencv2/core.hpp>
#include <vector>

#include "ColorNames.h"
#include "Fhog.h"

namespace rgbdbench::otr {

struct FeatureOptions {
    bool use_hog = true;
    bool use_color_names = true;  // only when a table is given
    bool use_gray = true;         // I/255 - 0.5, cell average
    bool use_depth = false;       // (depth - centre depth) / depth_range_mm, clipped to +-0.5
    float depth_range_mm = 1000.0f;
    int cell_px = 4;
};

class FeatureExtractor {
public:
    // table may be null: then no colour-names channels.
    FeatureExtractor(FeatureOptions options, std::shared_ptr<const ColorNamesTable> table);

    // rgb: CV_8UC3 (R,G,B); depth: CV_16UC1 of the same size in mm (0 = missing) or empty.
    // Returns the channels, each CV_32F of floor(rows/cell) x floor(cols/cell).
    std::vector<cv::Mat> Extract(const cv::Mat& rgb, const cv::Mat& depth) const;

    // How many channels Extract returns (with or without depth given).
    int ChannelCount(bool with_depth) const;
    const FeatureOptions& Options() const { return options_; }
    bool HasColorNames() const { return table_ != nullptr && options_.use_color_names; }

private:
    FeatureOptions options_;
    std::shared_ptr<const ColorNamesTable> table_;
};

}  // namespace rgbdbench::otr
