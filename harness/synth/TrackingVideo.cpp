#include "harness/synth/TrackingVideo.h"

#include <unistd.h>

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "harness/common/Error.h"
#include "harness/dataset/FramePrefetcher.h"

namespace rgbdbench::synth {

namespace fs = std::filesystem;

namespace {

constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;

struct LegendEntry {
    std::string text;
    cv::Scalar color;
    bool sample;  // a line in the entry's colour before the text
};

// Lays the entries out left to right, wrapping to a new row when one does not fit in `width`;
// draws them when `image` is given. Returns the height used.
int LayoutLegend(const std::vector<LegendEntry>& entries, int width, double font_scale,
                 cv::Mat* image) {
    const int thickness = std::max(1, static_cast<int>(std::lround(font_scale * 2)));
    const int row_height = static_cast<int>(std::lround(34 * font_scale)) + 6;
    const int sample = static_cast<int>(std::lround(30 * font_scale));
    const int pad = 8;
    int x = pad, row = 0;
    for (const LegendEntry& entry : entries) {
        int baseline = 0;
        const cv::Size text =
            cv::getTextSize(entry.text, kFont, font_scale, thickness + 2, &baseline);
        const int entry_width = (entry.sample ? sample + 6 : 0) + text.width + 2 * pad;
        if (x > pad && x + entry_width > width) {
            ++row;
            x = pad;
        }
        const int y = pad + row * row_height + text.height;
        if (image) {
            int text_x = x;
            if (entry.sample) {
                const int middle = y - text.height / 2;
                cv::line(*image, {x, middle}, {x + sample, middle}, entry.color, thickness + 2,
                         cv::LINE_AA);
                text_x += sample + 6;
            }
            DrawOutlinedText(*image, entry.text, {text_x, y}, entry.color, font_scale);
        }
        x += entry_width;
    }
    return 2 * pad + (row + 1) * row_height - 6;
}

int Even(int n) { return n + (n % 2); }

}  // namespace

cv::Mat MakeTrackingVideoFrame(const harness::Sequence& sequence, const harness::Frame& frame,
                               const std::vector<TrackerBoxes>& trackers,
                               const TrackingVideoParams& params) {
    TileStyle style;
    style.scale = params.scale;
    style.max_depth_m = params.max_depth_m;
    style.tracker_thickness = 2;
    style.font_scale = params.font_scale;
    const cv::Mat tile = MakeTrackingTile(sequence, frame, trackers, style);

    const auto index = static_cast<size_t>(frame.index);
    std::vector<LegendEntry> entries;
    entries.push_back({sequence.name + "  " + std::to_string(frame.index + 1) + "/" +
                           std::to_string(sequence.FrameCount()),
                       cv::Scalar(255, 255, 255), false});
    if (sequence.HasGroundTruth()) {
        const bool visible = metrics::IsPresent(sequence.ground_truth[index]);
        entries.push_back(
            {visible ? "ground truth" : "ground truth: absent", GroundTruthColor(), true});
    }
    for (size_t t = 0; t < trackers.size(); ++t) {
        const bool reported =
            index < trackers[t].boxes.size() && metrics::IsPresent(trackers[t].boxes[index]);
        entries.push_back({trackers[t].name + (reported ? "" : ": absent"), TrackerColor(t), true});
    }
    const int legend_height = LayoutLegend(entries, tile.cols, params.font_scale, nullptr);
    cv::Mat out(Even(legend_height + tile.rows), Even(tile.cols), CV_8UC3, cv::Scalar(32, 32, 32));
    tile.copyTo(out(cv::Rect(0, legend_height, tile.cols, tile.rows)));
    LayoutLegend(entries, tile.cols, params.font_scale, &out);
    return out;
}

void WriteTrackingVideo(const harness::Sequence& sequence,
                        const std::vector<TrackerBoxes>& trackers,
                        const TrackingVideoParams& params, const fs::path& out) {
    const std::string extension = out.extension().string();
    if (extension != ".mp4" && extension != ".avi")
        throw harness::Error(out.string() +
                             ": the video must be .mp4 (MPEG-4) or .avi (Motion JPEG)");
    if (!(params.fps > 0) || !(params.scale > 0) || !(params.max_depth_m > 0) ||
        !(params.font_scale > 0))
        throw harness::Error("video: fps, scale, max depth and font scale must be positive");
    if (out.has_parent_path()) fs::create_directories(out.parent_path());
    const fs::path partial = out.parent_path() / (out.stem().string() + ".partial-" +
                                                  std::to_string(getpid()) + extension);
    const int fourcc = extension == ".mp4" ? cv::VideoWriter::fourcc('m', 'p', '4', 'v')
                                           : cv::VideoWriter::fourcc('M', 'J', 'P', 'G');
    harness::FramePrefetcher frames(sequence, sequence.FrameCount(), 4);
    cv::VideoWriter writer;
    try {
        for (int i = 0; i < sequence.FrameCount(); ++i) {
            const cv::Mat image = MakeTrackingVideoFrame(sequence, frames.Next(), trackers, params);
            if (!writer.isOpened() &&
                !writer.open(partial.string(), cv::CAP_FFMPEG, fourcc, params.fps, image.size()))
                throw harness::Error(out.string() +
                                     ": OpenCV cannot open a video writer (FFmpeg "
                                     "backend, codec " +
                                     extension + ")");
            writer.write(image);
        }
        writer.release();
    } catch (...) {
        writer.release();
        std::error_code ignored;
        fs::remove(partial, ignored);
        throw;
    }
    std::error_code error;
    fs::rename(partial, out, error);
    if (error)
        throw harness::Error(out.string() +
                             ": cannot move the video into place: " + error.message());
}

}  // namespace rgbdbench::synth
