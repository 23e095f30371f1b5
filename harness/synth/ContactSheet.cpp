#include "harness/synth/ContactSheet.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "harness/common/Error.h"
#include "harness/dataset/FrameLoader.h"

namespace rgbdbench::synth {

cv::Mat MakeContactSheet(const harness::Sequence& sequence,
                         const std::vector<TrackerBoxes>& trackers,
                         const ContactSheetParams& params) {
    if (params.frames < 1 || params.columns < 1 || !(params.scale > 0) || !(params.max_depth_m > 0))
        throw harness::Error(
            "contact sheet: frames, columns, scale and max depth must be positive");
    const int n = std::min(params.frames, sequence.FrameCount());
    std::vector<int> indices;
    for (int k = 0; k < n; ++k)
        indices.push_back(
            n == 1 ? 0
                   : static_cast<int>(std::lround(k * (sequence.FrameCount() - 1.0) / (n - 1))));
    harness::FrameLoader loader(sequence);
    TileStyle style;
    style.scale = params.scale;
    style.max_depth_m = params.max_depth_m;
    std::vector<cv::Mat> tiles;
    for (int index : indices)
        tiles.push_back(MakeTrackingTile(sequence, loader.Load(index), trackers, style));
    const int columns = std::min(params.columns, static_cast<int>(tiles.size()));
    const int rows = (static_cast<int>(tiles.size()) + columns - 1) / columns;
    const int gap = 4, legend = 24;
    const cv::Size tile_size = tiles.front().size();
    cv::Mat sheet(legend + rows * (tile_size.height + gap), columns * (tile_size.width + gap) - gap,
                  CV_8UC3, cv::Scalar(32, 32, 32));
    for (size_t k = 0; k < tiles.size(); ++k) {
        const int r = static_cast<int>(k) / columns, c = static_cast<int>(k) % columns;
        tiles[k].copyTo(
            sheet(cv::Rect(c * (tile_size.width + gap), legend + r * (tile_size.height + gap),
                           tile_size.width, tile_size.height)));
    }
    int x = 6;
    auto legend_entry = [&](const std::string& text, const cv::Scalar& color) {
        DrawOutlinedText(sheet, text, {x, 17}, color, 0.45);
        x += 12 + 8 * static_cast<int>(text.size());
    };
    legend_entry(sequence.name, cv::Scalar(255, 255, 255));
    if (sequence.HasGroundTruth()) legend_entry("ground truth", GroundTruthColor());
    for (size_t t = 0; t < trackers.size(); ++t) legend_entry(trackers[t].name, TrackerColor(t));
    return sheet;
}

}  // namespace rgbdbench::synth
