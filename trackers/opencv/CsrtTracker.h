// opencv/csrt: OpenCV's CSR-DCF tracker (Lukezic et al., CVPR 2017), cv::TrackerCSRT.
#pragma once

#include <opencv2/tracking.hpp>
#include <string>

#include "OpenCvTracker.h"
#include "ParameterTable.h"

namespace rgbdbench::trackers {

// The JSON keys of opencv/csrt: OpenCV's field names, each default OpenCV's own.
const ParameterTable<cv::TrackerCSRT::Params>& CsrtParameterTable();

// The default-parameter JSON of opencv/csrt (valid for the life of the library).
const char* CsrtDefaultParametersJson();
// Its parameter schema (plugin_abi.h), from the same table.
const char* CsrtParameterSchemaJson();

class CsrtTracker final : public ModernOpenCvTracker {
public:
    // parameters_json: a JSON object with any subset of CsrtParameterTable()'s keys.
    // Throws BadParameters on an unknown key, a wrong type or a value out of range.
    explicit CsrtTracker(const std::string& parameters_json);
};

}  // namespace rgbdbench::trackers
