// Decoding frame i of a sequence from its PNG files.
#pragma once

#include <filesystem>
#include <string>

#include "harness/dataset/Frame.h"
#include "harness/dataset/Sequence.h"

namespace rgbdbench::harness {

// Decodes frames one after another, reusing the previous decode when consecutive frames name the
// same file (frames.json repeats entries). Throws Error naming the file for a missing or
// unreadable PNG, depth that is not 16-bit single-channel, or RGB and depth of different sizes.
class FrameLoader {
public:
    explicit FrameLoader(const Sequence& sequence) : sequence_(sequence) {}
    Frame Load(int index);

private:
    const Sequence& sequence_;
    std::filesystem::path last_rgb_path_, last_depth_path_;
    cv::Mat last_rgb_, last_depth_;
};

// Raw PTB depth: mm = (v >> 3) | ((v & 7) << 13), in place.
void DecodePtbBitRotatedDepth(cv::Mat& depth);

}  // namespace rgbdbench::harness
