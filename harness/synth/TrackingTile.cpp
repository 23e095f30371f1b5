#include "harness/synth/TrackingTile.h"

#include <cmath>
#include <iterator>
#include <opencv2/imgproc.hpp>

namespace rgbdbench::synth {

namespace {

const cv::Scalar kTrackerColors[] = {{40, 40, 240},  {240, 160, 40},  {220, 60, 220},
                                     {40, 220, 240}, {200, 200, 200}, {120, 80, 255}};

void DrawBox(cv::Mat& image, const metrics::MaybeBox& box, double scale, const cv::Scalar& color,
             int thickness) {
    if (!metrics::IsPresent(box)) return;
    cv::rectangle(image,
                  cv::Rect(static_cast<int>(std::lround(box->x * scale)),
                           static_cast<int>(std::lround(box->y * scale)),
                           static_cast<int>(std::lround(box->w * scale)),
                           static_cast<int>(std::lround(box->h * scale))),
                  color, thickness, cv::LINE_AA);
}

}  // namespace

cv::Scalar GroundTruthColor() { return {60, 220, 60}; }

cv::Scalar TrackerColor(size_t t) { return kTrackerColors[t % std::size(kTrackerColors)]; }

void DrawOutlinedText(cv::Mat& image, const std::string& text, cv::Point at,
                      const cv::Scalar& color, double font_scale) {
    const int thickness = std::max(1, static_cast<int>(std::lround(font_scale * 2)));
    cv::putText(image, text, at, cv::FONT_HERSHEY_SIMPLEX, font_scale, cv::Scalar(0, 0, 0),
                thickness + 2, cv::LINE_AA);
    cv::putText(image, text, at, cv::FONT_HERSHEY_SIMPLEX, font_scale, color, thickness,
                cv::LINE_AA);
}

cv::Mat MakeTrackingTile(const harness::Sequence& sequence, const harness::Frame& frame,
                         const std::vector<TrackerBoxes>& trackers, const TileStyle& style) {
    const int index = frame.index;
    cv::Mat bgr, rgb_small;
    cv::cvtColor(frame.rgb, bgr, cv::COLOR_RGB2BGR);
    cv::resize(bgr, rgb_small, cv::Size(), style.scale, style.scale,
               style.scale < 1 ? cv::INTER_AREA : cv::INTER_LINEAR);
    cv::Mat depth_small(rgb_small.size(), CV_8UC3, cv::Scalar(0, 0, 0));
    if (!frame.depth.empty()) {
        cv::Mat depth8, colored, missing;
        frame.depth.convertTo(depth8, CV_8U, 255.0 / (style.max_depth_m * 1000.0));
        cv::applyColorMap(255 - depth8, colored, cv::COLORMAP_JET);  // near = red, far = blue
        cv::compare(frame.depth, 0, missing, cv::CMP_EQ);
        colored.setTo(cv::Scalar(0, 0, 0), missing);
        cv::resize(colored, depth_small, rgb_small.size(), 0, 0, cv::INTER_NEAREST);
    }
    for (cv::Mat* image : {&rgb_small, &depth_small}) {
        if (sequence.HasGroundTruth())
            DrawBox(*image, sequence.ground_truth[static_cast<size_t>(index)], style.scale,
                    GroundTruthColor(), style.tracker_thickness + 1);
        for (size_t t = 0; t < trackers.size(); ++t)
            if (index < static_cast<int>(trackers[t].boxes.size()))
                DrawBox(*image, trackers[t].boxes[static_cast<size_t>(index)], style.scale,
                        TrackerColor(t), style.tracker_thickness);
    }
    std::string label = "#" + std::to_string(index + 1);
    if (sequence.HasGroundTruth() &&
        !metrics::IsPresent(sequence.ground_truth[static_cast<size_t>(index)]))
        label += " target not visible";
    const int line = static_cast<int>(std::lround(40 * style.font_scale));
    DrawOutlinedText(rgb_small, label, {6, line}, cv::Scalar(255, 255, 255), style.font_scale);
    cv::Mat tile;
    cv::hconcat(rgb_small, depth_small, tile);
    return tile;
}

}  // namespace rgbdbench::synth
