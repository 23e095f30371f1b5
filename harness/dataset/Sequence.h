// A sequence as the harness sees it, independent of the dataset it came from: where frame i's
// two images are, how depth is encoded, the intrinsics, the initial box, ground truth and
// categories. Frames themselves are loaded lazily (FrameLoader, FramePrefetcher).
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "metrics/Box.h"

namespace rgbdbench::harness {

enum class DepthEncoding {
    kMillimetres,    // plain 16-bit mm, 0 = missing (STC, PTB corrected_depth/)
    kPtbBitRotated,  // raw PTB: mm = (v >> 3) | ((v & 7) << 13)
};

struct Intrinsics {
    double fx = 0, fy = 0, cx = 0, cy = 0;
};

// The files frame i is decoded from: rgb an 8-bit colour PNG or JPEG, depth a 16-bit PNG
// encoded as Sequence::depth_encoding says.
struct FramePaths {
    std::filesystem::path rgb;
    std::filesystem::path depth;  // empty for colour-only data
};

// Invariants: frames.size() >= 1; ground_truth is empty (no ground truth) or has
// frames.size() entries.
struct Sequence {
    std::string name;
    std::string dataset;  // "ptb", "stc" or "vot" (the layout it was read from)
    std::filesystem::path root;
    std::vector<FramePaths> frames;
    DepthEncoding depth_encoding = DepthEncoding::kMillimetres;
    Intrinsics intrinsics;
    metrics::Box init_box;
    std::vector<metrics::MaybeBox> ground_truth;
    std::filesystem::path ground_truth_file;  // where ground_truth came from (for messages)
    // Non-empty when the ground truth is not an annotation but a reference (e.g. another
    // tracker's output); every table then says so.
    std::string ground_truth_note;
    std::vector<std::string> categories;
    // Per-frame attributes (VOT *.tag / *.label files: name -> one flag per frame); a sequence
    // is in the category of every tag set on at least one of its frames.
    std::map<std::string, std::vector<bool>> frame_tags;
    metrics::ImageSize image_size;  // of the colour frames (the VOT toolkit bounds overlaps by it)

    int FrameCount() const { return static_cast<int>(frames.size()); }
    bool HasGroundTruth() const { return !ground_truth.empty(); }
};

}  // namespace rgbdbench::harness
