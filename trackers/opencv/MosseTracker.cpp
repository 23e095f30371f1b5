#include "MosseTracker.h"

#include <stdexcept>

#include "ParameterTable.h"

namespace rgbdbench::trackers {

const char* MosseDefaultParametersJson() { return "{}"; }
const char* MosseParameterSchemaJson() { return "[]"; }

MosseTracker::MosseTracker(const std::string& parameters_json) : OpenCvTracker(InputImage::kGray) {
    const nlohmann::json parameters = ParseJsonObject(parameters_json, "opencv/mosse");
    if (!parameters.empty())
        throw UnknownParameter(parameters.items().begin().key(), "opencv/mosse", "(none)");
}

void MosseTracker::Start(const cv::Mat& image, const cv::Rect2d& box) {
    tracker_ = cv::legacy::TrackerMOSSE::create();
    if (!tracker_->init(image, box)) throw std::runtime_error("OpenCV's MOSSE init failed");
}

bool MosseTracker::Track(const cv::Mat& image, cv::Rect2d& box) {
    return tracker_->update(image, box);
}

}  // namespace rgbdbench::trackers
