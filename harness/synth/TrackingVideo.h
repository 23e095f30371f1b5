// A tracking video of one sequence: every frame as a tile (TrackingTile.h: RGB beside depth,
// ground truth and every tracker's box), under a legend that names the sequence, the frame and
// each tracker in its colour (with "absent" while it reports the target absent). Written with
// OpenCV's VideoWriter: MPEG-4 part 2 ('mp4v') for .mp4, Motion JPEG for .avi.
#pragma once

#include <filesystem>
#include <vector>

#include "harness/dataset/Sequence.h"
#include "harness/synth/TrackingTile.h"

namespace rgbdbench::synth {

struct TrackingVideoParams {
    double fps = 15;
    double scale = 1.0;  // of each image
    double max_depth_m = 4.5;
    double font_scale = 0.6;  // legend and frame label
};

// The video's frame `index` (BGR, even width and height, the legend above the tile).
cv::Mat MakeTrackingVideoFrame(const harness::Sequence& sequence, const harness::Frame& frame,
                               const std::vector<TrackerBoxes>& trackers,
                               const TrackingVideoParams& params);

// Writes every frame to `out` (.mp4 or .avi) through a temporary file renamed at the end, so an
// interrupted run leaves no half video. Throws harness::Error for another extension, params out
// of range, a frame that cannot be loaded, or a writer that cannot be opened (naming the file).
void WriteTrackingVideo(const harness::Sequence& sequence,
                        const std::vector<TrackerBoxes>& trackers,
                        const TrackingVideoParams& params, const std::filesystem::path& out);

}  // namespace rgbdbench::synth
