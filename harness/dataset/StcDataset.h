// STC layout (docs/benchmark.md): <seq>/RGB/%08d.png, <seq>/Depth/%08d.png (16-bit mm),
// ground truth x,y,w,h per frame whose first row is the initialisation box.
#pragma once

#include <filesystem>

#include "harness/dataset/DatasetOptions.h"
#include "harness/dataset/Sequence.h"

namespace rgbdbench::harness {

// True if the folder looks like one STC sequence (has RGB/ and Depth/).
bool IsStcSequence(const std::filesystem::path& folder);

// Ground truth is looked up as <seq>/groundtruth.txt, <seq>/<seq>.txt, <seq>/GT_<seq>.txt, then
// options.ground_truth_dir/{GT_<seq>,<seq>}.txt.
Sequence LoadStcSequence(const std::filesystem::path& folder, const DatasetOptions& options);

}  // namespace rgbdbench::harness
