// How to read one dataset folder: the "datasets" entries of an experiment config.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "harness/dataset/BoxFile.h"
#include "harness/dataset/Sequence.h"

namespace rgbdbench::harness {

enum class DatasetLayout { kAuto, kPtb, kStc, kVot };
enum class DepthSource {
    kAuto,       // PTB: corrected_depth/ when present, else depth/ (raw bit-rotated)
    kRaw,        // PTB depth/ (bit-rotated)
    kCorrected,  // PTB corrected_depth/ (plain mm, Bibi et al. 2016)
};

struct DatasetOptions {
    std::filesystem::path path;  // a folder of sequences, or one sequence folder
    DatasetLayout layout = DatasetLayout::kAuto;
    DepthSource depth = DepthSource::kAuto;
    std::vector<std::string> sequences;  // only these sequences; empty = all
    int max_frames = 0;                  // score only the first N frames; 0 = all
    // Ground truth from elsewhere, e.g. a reference tracker's output on a sequence whose real
    // ground truth is hidden: <ground_truth_dir>/<seq>.txt (or GT_<seq>.txt).
    std::filesystem::path ground_truth_dir;
    BoxFormat ground_truth_format = BoxFormat::kXYWH;
    std::string ground_truth_note;  // e.g. "reference: DAL's published boxes, not annotations"
    // JSON sidecar {"<seq>": ["rigid", "small", ...]}; default <path>/categories.json if present.
    std::filesystem::path categories_file;
    // Camera intrinsics when the dataset has none (STC, VOT); PTB reads K from frames.json.
    std::optional<Intrinsics> intrinsics;
};

// Kinect v1 / Xtion nominal intrinsics for 640x480, used when a dataset carries none.
constexpr Intrinsics kDefaultIntrinsics{575.8157496, 575.8157496, 320.0, 240.0};

}  // namespace rgbdbench::harness
