// One decoded RGB-D frame, with the files it was decoded from.
#pragma once

#include <opencv2/core.hpp>

#include "harness/dataset/Sequence.h"

namespace rgbdbench::harness {

// Invariant: rgb is CV_8UC3 in R,G,B order; depth is CV_16UC1 millimetres (0 = missing) of the
// same size, or empty for colour-only data. Both may share memory with other frames (PTB repeats
// files): treat them as read-only. paths names the files rgb and depth were decoded from (empty
// when not decoded from files) and depth_encoding what the depth file holds, so that a tracker
// in another process can be sent the files themselves (TraX "path" images).
struct Frame {
    int index = 0;
    cv::Mat rgb;
    cv::Mat depth;
    FramePaths paths;
    DepthEncoding depth_encoding = DepthEncoding::kMillimetres;
};

}  // namespace rgbdbench::harness
