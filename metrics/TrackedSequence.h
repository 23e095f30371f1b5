// One tracker's output on one sequence, next to the ground truth: the input of every metric.
#pragma once

#include <string>
#include <vector>

#include "metrics/Box.h"

namespace rgbdbench::metrics {

// Invariant: ground_truth, prediction and confidence have the same length (one entry per
// frame); confidence may be empty when the tracker gave none (then present = 1, absent = 0).
struct TrackedSequence {
    std::string name;
    std::vector<MaybeBox> ground_truth;
    std::vector<MaybeBox> prediction;
    std::vector<double> confidence;
    // Categories (PTB: human, animal, ...) or attributes (STC: IV, DV, ...) of the sequence.
    std::vector<std::string> categories;
    // The images' size: the VOT toolkit's overlap is bounded by the image (vot_lt_toolkit).
    ImageSize image_size;
};

}  // namespace rgbdbench::metrics
