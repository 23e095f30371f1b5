// What the three OpenCV wrappers share: turning an ABI frame into the image OpenCV wants,
// checking the initial box, and mapping OpenCV's boolean update() onto the ABI result.
//
// Presence and confidence: OpenCV's update() returns false when the tracker's own loss test fires
// (CSRT: peak of the correlation response < psr_threshold; KCF: peak response < detect_thresh;
// MOSSE: peak-to-sidelobe ratio < 5.7, fixed inside OpenCV). We then report the target absent
// with confidence 0. Otherwise it is present at OpenCV's box with confidence 1. None of the three
// exposes its peak value through OpenCV's public API (not in 4.6, not in the legacy API), so no
// graded confidence or diagnostic is available without patching OpenCV; long-term Pr/Re curves of
// these trackers therefore have a single operating point.
//
// OpenCV 4.6's CSRT overwrites its target centre with (-1, -1) when it reports the target lost,
// so after one lost frame it searches the image corner and in practice never finds the target
// again (KCF and MOSSE keep their last position and do). The wrapper cannot reach that private
// state; it reports what OpenCV does. With the default psr_threshold (0.035) a loss is rare.
//
// Every Init builds a fresh OpenCV tracker: OpenCV's trackers are not safe to re-initialise
// (KCF, for one, appends its descriptor list again on a second init()).
#pragma once

#include <functional>
#include <opencv2/core.hpp>
#include <opencv2/tracking.hpp>
#include <rgbdbench/plugin.hpp>

namespace rgbdbench::trackers {

class OpenCvTracker : public Tracker {
public:
    void Init(const RgbdbenchFrame& frame, const RgbdbenchBox& box) final;
    TrackResult Update(const RgbdbenchFrame& frame) final;

protected:
    enum class InputImage {
        kBgr,   // 8-bit 3-channel, B,G,R (CSRT and KCF: colour names and HSV expect this order)
        kGray,  // 8-bit 1-channel (MOSSE converts to grey itself; converting once here is cheaper)
    };
    explicit OpenCvTracker(InputImage input) : input_(input) {}

    // Creates a fresh OpenCV tracker and initialises it on image at box (inside the image).
    virtual void Start(const cv::Mat& image, const cv::Rect2d& box) = 0;
    // OpenCV's update(): false = OpenCV reports the target lost (box is then unspecified).
    virtual bool Track(const cv::Mat& image, cv::Rect2d& box) = 0;

private:
    // The frame as input_ asks, converted into image_ (whose buffer is reused frame to frame).
    const cv::Mat& Convert(const RgbdbenchFrame& frame);

    InputImage input_;
    cv::Mat image_;
    bool started_ = false;
};

// The wrapper for trackers on OpenCV's current cv::Tracker API (CSRT, KCF). That API takes and
// returns integer boxes; the initial box is rounded to the nearest pixel edges.
class ModernOpenCvTracker : public OpenCvTracker {
protected:
    using Factory = std::function<cv::Ptr<cv::Tracker>()>;
    enum class Training {
        kInInit,         // init() learns the model from the first frame (CSRT)
        kInFirstUpdate,  // init() only sets up; the first update() learns from the frame it
                         // is given without searching it (KCF). Start() then calls update()
                         // on the first frame, or the model would be learnt from the second
                         // frame at the first frame's box and lag one frame behind.
    };
    ModernOpenCvTracker(Factory create, Training training)
        : OpenCvTracker(InputImage::kBgr), create_(std::move(create)), training_(training) {}

    void Start(const cv::Mat& image, const cv::Rect2d& box) final;
    bool Track(const cv::Mat& image, cv::Rect2d& box) final;

private:
    Factory create_;
    Training training_;
    cv::Ptr<cv::Tracker> tracker_;
};

}  // namespace rgbdbench::trackers
