// One frame of a sequence as the contact sheet and the tracking video show it: the RGB image
// beside its colour-mapped depth, the ground-truth box (green) and every tracker's box drawn on
// both, and the frame number.
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "harness/dataset/Frame.h"
#include "harness/dataset/Sequence.h"

namespace rgbdbench::synth {

struct TrackerBoxes {
    std::string name;
    std::vector<metrics::MaybeBox> boxes;  // one per frame; absent = reported "not visible"
};

struct TileStyle {
    double scale = 0.5;         // of each image
    double max_depth_m = 4.5;   // depth colour map range: 0 .. max (missing depth is black)
    int tracker_thickness = 1;  // px; the ground truth is one px thicker
    double font_scale = 0.45;   // of the frame label (Hershey simplex)
};

// The colour (BGR) of the ground truth, and of tracker t (a fixed palette, repeating).
cv::Scalar GroundTruthColor();
cv::Scalar TrackerColor(size_t t);

// Text with a dark outline, readable on any background; `at` is the baseline's left end.
void DrawOutlinedText(cv::Mat& image, const std::string& text, cv::Point at,
                      const cv::Scalar& color, double font_scale);

// The BGR tile of `frame` (frame.index into the sequence's ground truth and the boxes).
cv::Mat MakeTrackingTile(const harness::Sequence& sequence, const harness::Frame& frame,
                         const std::vector<TrackerBoxes>& trackers, const TileStyle& style);

}  // namespace rgbdbench::synth
