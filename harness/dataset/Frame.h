// One decoded RGB-D frame.
#pragma once

#include <opencv2/core.hpp>

namespace rgbdbench::harness {

// Invariant: rgb is CV_8UC3 in R,G,B order; depth is CV_16UC1 millimetres (0 = missing) of the
// same size, or empty for colour-only data. Both may share memory with other frames (PTB repeats
// files): treat them as read-only.
struct Frame {
    int index = 0;
    cv::Mat rgb;
    cv::Mat depth;
};

}  // namespace rgbdbench::harness
