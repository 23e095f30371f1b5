// Princeton Tracking Benchmark layout (docs/benchmark.md): rgb/, depth/ or corrected_depth/,
// frames.json pairing frame i with entry i (entries repeat), init.txt, optional <seq>.txt.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "harness/dataset/DatasetOptions.h"
#include "harness/dataset/Sequence.h"

namespace rgbdbench::harness {

// What frames.json says: per frame the colour and depth file's timestamp and id, and K.
struct PtbFrameList {
    Intrinsics intrinsics;
    std::vector<long long> image_timestamp, image_id, depth_timestamp, depth_id;  // `length` each
};

// Parses frames.json text; `where` names the file in messages. Throws Error for invalid JSON,
// missing keys, arrays shorter than `length`, non-integers and a bad K.
PtbFrameList ParsePtbFramesJson(const std::string& text, const std::string& where);

// True if the folder looks like one PTB sequence (has frames.json).
bool IsPtbSequence(const std::filesystem::path& folder);

// Reads one sequence's metadata and checks that every frame file exists. Ground truth comes
// from <folder>/<name>.txt when present, or from options.ground_truth_dir. Categories are
// filled in by the caller (LoadDataset).
Sequence LoadPtbSequence(const std::filesystem::path& folder, const DatasetOptions& options);

}  // namespace rgbdbench::harness
