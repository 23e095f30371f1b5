// A contact sheet of a sequence: sampled frames as tiles, each the RGB image beside its
// colour-mapped depth, with the ground-truth box (green) and any trackers' boxes drawn on both.
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "harness/dataset/Sequence.h"
#include "harness/synth/TrackingTile.h"

namespace rgbdbench::synth {

struct ContactSheetParams {
    int frames = 8;            // tiles, sampled evenly from the first to the last frame
    int columns = 2;           // tiles per row
    double scale = 0.5;        // of each image in a tile
    double max_depth_m = 4.5;  // depth colour map range: 0 .. max (missing depth is black)
};

// BGR image (for cv::imwrite). Throws harness::Error for params out of range or a frame that
// cannot be loaded.
cv::Mat MakeContactSheet(const harness::Sequence& sequence,
                         const std::vector<TrackerBoxes>& trackers,
                         const ContactSheetParams& params);

}  // namespace rgbdbench::synth
