// Reading a benchmark sequence (any layout the harness knows) into plugin-ABI frames for the
// in-process measurements of bench/ and tools/: the harness loads, the tracker sees exactly
// what a plugin would see.
#pragma once

#include <rgbdbench/plugin_abi.h>
#include <filesystem>
#include <string>
#include <vector>

#include "harness/dataset/Frame.h"
#include "harness/dataset/Sequence.h"

namespace rgbdbench::tools {

// Every sequence of the dataset folder (or the one sequence folder).
std::vector<harness::Sequence> LoadSequences(const std::filesystem::path& folder);

// The ABI view of a decoded frame (its mats must outlive the result).
RgbdbenchFrame AbiFrame(const harness::Frame& frame, const harness::Sequence& sequence);

// The rendered suite's true target mask of frame i (mask/m-<id>.png, id from the colour
// file name r-<timestamp>-<id>.png), CV_8U 255 = visible; empty when the file is missing.
cv::Mat SuiteMask(const harness::Sequence& sequence, int index);

// The otr tracker's parameter JSON for OTR-VS (preimage true) or OTR-3D-VS (false), both
// without view-specific snapshots (the plugin's default is the full OTR), plus extra_members
// (e.g. "\"color_names_path\": \"...\"", may be empty).
std::string OtrVariantParameters(bool preimage, const std::string& extra_members);

}  // namespace rgbdbench::tools
