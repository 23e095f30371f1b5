#include "OpenCvTracker.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>

namespace rgbdbench::trackers {
namespace {

std::string Describe(const RgbdbenchBox& b) {
    return "(x " + std::to_string(b.x) + ", y " + std::to_string(b.y) + ", w " +
           std::to_string(b.w) + ", h " + std::to_string(b.h) + ")";
}

}  // namespace

const cv::Mat& OpenCvTracker::Convert(const RgbdbenchFrame& frame) {
    if (frame.rgb == nullptr) throw std::invalid_argument("the OpenCV trackers need colour");
    if (frame.width <= 0 || frame.height <= 0)
        throw std::invalid_argument("frame is " + std::to_string(frame.width) + "x" +
                                    std::to_string(frame.height) + " pixels");
    if (frame.rgb_stride_bytes < 3 * static_cast<int64_t>(frame.width))
        throw std::invalid_argument("rgb_stride_bytes " + std::to_string(frame.rgb_stride_bytes) +
                                    " is less than 3 * width");
    // A header over the harness's memory, no copy. cv::Mat has no read-only constructor; cvtColor
    // only reads its source, so the const_cast never leads to a write.
    const cv::Mat rgb(frame.height, frame.width, CV_8UC3, const_cast<uint8_t*>(frame.rgb),
                      static_cast<size_t>(frame.rgb_stride_bytes));
    cv::cvtColor(rgb, image_, input_ == InputImage::kBgr ? cv::COLOR_RGB2BGR : cv::COLOR_RGB2GRAY);
    return image_;
}

void OpenCvTracker::Init(const RgbdbenchFrame& frame, const RgbdbenchBox& box) {
    started_ = false;
    if (!(std::isfinite(box.x) && std::isfinite(box.y) && box.w > 0 && box.h > 0 &&
          std::isfinite(box.w) && std::isfinite(box.h)))
        throw std::invalid_argument("initial box " + Describe(box) + " is empty or not finite");
    if (box.x >= frame.width || box.y >= frame.height || box.x + box.w <= 0 || box.y + box.h <= 0)
        throw std::invalid_argument("initial box " + Describe(box) + " lies outside the " +
                                    std::to_string(frame.width) + "x" +
                                    std::to_string(frame.height) + " frame");
    Start(Convert(frame), cv::Rect2d(box.x, box.y, box.w, box.h));
    started_ = true;
}

TrackResult OpenCvTracker::Update(const RgbdbenchFrame& frame) {
    if (!started_) throw std::logic_error("update before a successful init");
    cv::Rect2d box;
    if (!Track(Convert(frame), box)) return TrackResult::Absent(0.0);
    return TrackResult::At({box.x, box.y, box.width, box.height}, 1.0);
}

void ModernOpenCvTracker::Start(const cv::Mat& image, const cv::Rect2d& box) {
    // Round the edges, not the size, so the integer box covers the same pixels.
    const int x0 = cvRound(box.x), y0 = cvRound(box.y);
    const int x1 = cvRound(box.x + box.width), y1 = cvRound(box.y + box.height);
    tracker_ = create_();
    cv::Rect rect(x0, y0, std::max(1, x1 - x0), std::max(1, y1 - y0));
    tracker_->init(image, rect);
    if (training_ == Training::kInFirstUpdate && !tracker_->update(image, rect))
        throw std::runtime_error("OpenCV could not learn the target from the first frame");
}

bool ModernOpenCvTracker::Track(const cv::Mat& image, cv::Rect2d& box) {
    cv::Rect rect;
    const bool found = tracker_->update(image, rect);
    box = rect;
    return found;
}

}  // namespace rgbdbench::trackers
