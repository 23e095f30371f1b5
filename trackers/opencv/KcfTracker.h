// opencv/kcf: OpenCV's kernelized correlation filter (Henriques et al., TPAMI 2015) with
// colour-names features (Danelljan et al., CVPR 2014), cv::TrackerKCF.
#pragma once

#include <opencv2/tracking.hpp>
#include <string>

#include "OpenCvTracker.h"
#include "ParameterTable.h"

namespace rgbdbench::trackers {

// The JSON keys of opencv/kcf: OpenCV's field names, each default OpenCV's own.
const ParameterTable<cv::TrackerKCF::Params>& KcfParameterTable();

// The default-parameter JSON of opencv/kcf (valid for the life of the library).
const char* KcfDefaultParametersJson();
// Its parameter schema (plugin_abi.h), from the same table.
const char* KcfParameterSchemaJson();

class KcfTracker final : public ModernOpenCvTracker {
public:
    // parameters_json: a JSON object with any subset of KcfParameterTable()'s keys.
    // Throws BadParameters on an unknown key, a wrong type or a value out of range.
    explicit KcfTracker(const std::string& parameters_json);
};

}  // namespace rgbdbench::trackers
