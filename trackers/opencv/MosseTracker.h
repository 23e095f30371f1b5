// opencv/mosse: OpenCV's MOSSE correlation filter (Bolme et al., CVPR 2010),
// cv::legacy::TrackerMOSSE. It has no parameters; it tracks on grey levels and reports the target
// lost when the peak-to-sidelobe ratio drops below 5.7 (fixed inside OpenCV).
#pragma once

#include <opencv2/tracking.hpp>  // must come before tracking_legacy.hpp
#include <opencv2/tracking/tracking_legacy.hpp>
#include <string>

#include "OpenCvTracker.h"

namespace rgbdbench::trackers {

// The default-parameter JSON of opencv/mosse: "{}" (it has no parameters).
const char* MosseDefaultParametersJson();
// Its parameter schema (plugin_abi.h): no parameters.
const char* MosseParameterSchemaJson();

class MosseTracker final : public OpenCvTracker {
public:
    // parameters_json must be an empty JSON object; any key is an unknown parameter.
    explicit MosseTracker(const std::string& parameters_json);

private:
    void Start(const cv::Mat& image, const cv::Rect2d& box) override;
    bool Track(const cv::Mat& image, cv::Rect2d& box) override;

    // The legacy API, used directly rather than through cv::legacy::upgradeTrackingAPI, keeps
    // MOSSE's sub-pixel box (the current API rounds it to integers).
    cv::Ptr<cv::legacy::TrackerMOSSE> tracker_;
};

}  // namespace rgbdbench::trackers
