#include "harness/synth/ContactSheet.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "harness/common/Error.h"
#include "harness/dataset/FrameLoader.h"

namespace rgbdbench::synth {

namespace {

// Tracker colours (BGR), ground truth is green.
const cv::Scalar kGroundTruthColor(60, 220, 60);
const cv::Scalar kTrackerColors[] = {{40, 40, 240}, {240, 160, 40}, {220, 60, 220},
                                     {40, 220, 240}, {200, 200, 200}, {120, 80, 255}};

void DrawBox(cv::Mat& image, const metrics::MaybeBox& box, double scale, const cv::Scalar& color,
             int thickness) {
    if (!box) return;
    cv::rectangle(image,
                  cv::Rect(static_cast<int>(std::lround(box->x * scale)),
                           static_cast<int>(std::lround(box->y * scale)),
                           static_cast<int>(std::lround(box->w * scale)),
                           static_cast<int>(std::lround(box->h * scale))),
                  color, thickness, cv::LINE_AA);
}

void Label(cv::Mat& image, const std::string& text, cv::Point at, const cv::Scalar& color) {
    cv::putText(image, text, at, cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(0, 0, 0), 3, cv::LINE_AA);
    cv::putText(image, text, at, cv::FONT_HERSHEY_SIMPLEX, 0.45, color, 1, cv::LINE_AA);
}

}  // namespace

cv::Mat MakeContactSheet(const harness::Sequence& sequence, const std::vector<TrackerBoxes>& trackers,
                         const ContactSheetParams& params) {
    if (params.frames < 1 || params.columns < 1 || !(params.scale > 0) || !(params.max_depth_m > 0))
        throw harness::Error("contact sheet: frames, columns, scale and max depth must be positive");
    const int n = std::min(params.frames, sequence.FrameCount());
    std::vector<int> indices;
    for (int k = 0; k < n; ++k)
        indices.push_back(n == 1 ? 0 : static_cast<int>(std::lround(k * (sequence.FrameCount() - 1.0) / (n - 1))));
    harness::FrameLoader loader(sequence);
    std::vector<cv::Mat> tiles;
    for (int index : indices) {
        const harness::Frame frame = loader.Load(index);
        cv::Mat bgr, rgb_small;
        cv::cvtColor(frame.rgb, bgr, cv::COLOR_RGB2BGR);
        cv::resize(bgr, rgb_small, cv::Size(), params.scale, params.scale, cv::INTER_AREA);
        cv::Mat depth_small(rgb_small.size(), CV_8UC3, cv::Scalar(0, 0, 0));
        if (!frame.depth.empty()) {
            cv::Mat depth8, colored, missing;
            frame.depth.convertTo(depth8, CV_8U, 255.0 / (params.max_depth_m * 1000.0));
            cv::applyColorMap(255 - depth8, colored, cv::COLORMAP_JET);  // near = red, far = blue
            cv::compare(frame.depth, 0, missing, cv::CMP_EQ);
            colored.setTo(cv::Scalar(0, 0, 0), missing);
            cv::resize(colored, depth_small, rgb_small.size(), 0, 0, cv::INTER_NEAREST);
        }
        for (cv::Mat* image : {&rgb_small, &depth_small}) {
            if (sequence.HasGroundTruth()) DrawBox(*image, sequence.ground_truth[index], params.scale, kGroundTruthColor, 2);
            for (size_t t = 0; t < trackers.size(); ++t)
                if (index < static_cast<int>(trackers[t].boxes.size()))
                    DrawBox(*image, trackers[t].boxes[index], params.scale,
                            kTrackerColors[t % std::size(kTrackerColors)], 1);
        }
        std::string label = "#" + std::to_string(index + 1);
        if (sequence.HasGroundTruth() && !sequence.ground_truth[index]) label += " target not visible";
        Label(rgb_small, label, {6, 18}, cv::Scalar(255, 255, 255));
        cv::Mat tile;
        cv::hconcat(rgb_small, depth_small, tile);
        tiles.push_back(tile);
    }
    const int columns = std::min(params.columns, static_cast<int>(tiles.size()));
    const int rows = (static_cast<int>(tiles.size()) + columns - 1) / columns;
    const int gap = 4, legend = 24;
    const cv::Size tile_size = tiles.front().size();
    cv::Mat sheet(legend + rows * (tile_size.height + gap), columns * (tile_size.width + gap) - gap, CV_8UC3,
                  cv::Scalar(32, 32, 32));
    for (size_t k = 0; k < tiles.size(); ++k) {
        const int r = static_cast<int>(k) / columns, c = static_cast<int>(k) % columns;
        tiles[k].copyTo(sheet(cv::Rect(c * (tile_size.width + gap), legend + r * (tile_size.height + gap),
                                       tile_size.width, tile_size.height)));
    }
    int x = 6;
    auto legend_entry = [&](const std::string& text, const cv::Scalar& color) {
        Label(sheet, text, {x, 17}, color);
        x += 12 + 8 * static_cast<int>(text.size());
    };
    legend_entry(sequence.name, cv::Scalar(255, 255, 255));
    if (sequence.HasGroundTruth()) legend_entry("ground truth", kGroundTruthColor);
    for (size_t t = 0; t < trackers.size(); ++t)
        legend_entry(trackers[t].name, kTrackerColors[t % std::size(kTrackerColors)]);
    return sheet;
}

}  // namespace rgbdbench::synth
