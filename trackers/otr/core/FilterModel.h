// One localisation model of the DCF: the filter spectra (one per feature channel) with the
// channel reliability weights that go with them. The current filter and every view-specific
// snapshot are FilterModels; a snapshot is a frozen copy of the current one.
#pragma once

#include <opencv2/core.hpp>
#include <vector>

namespace rgbdbench::otr {

struct FilterModel {
    std::vector<cv::Mat> spectra;  // CV_32FC2, the feature-map size, one per channel
    std::vector<float> weights;    // sum 1, one per channel

    bool Empty() const { return spectra.empty(); }
    // A copy that shares no pixels with this one (cv::Mat copies share by default, and the
    // current filter is blended in place every frame).
    FilterModel Clone() const {
        FilterModel c;
        c.spectra.reserve(spectra.size());
        for (const auto& s : spectra) c.spectra.push_back(s.clone());
        c.weights = weights;
        return c;
    }
};

}  // namespace rgbdbench::otr
