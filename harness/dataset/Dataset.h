// Loading a dataset folder of any known layout: a folder of sequences or a single sequence.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "harness/dataset/DatasetOptions.h"
#include "harness/dataset/Sequence.h"

namespace rgbdbench::harness {

// A subfolder of a dataset folder that is not a sequence of any layout, and why.
struct SkippedFolder {
    std::filesystem::path folder;
    std::string reason;  // e.g. "has rgb/ but no frames.json"
};

// Detects the layout when options.layout is kAuto, loads every (selected) sequence sorted by
// name, attaches categories from the sidecar and truncates to max_frames. Throws Error naming the
// folder when nothing recognisable is there or a selected sequence is missing. Subfolders that
// are no sequence (hidden ones, starting with '.', aside) are listed in `skipped` when given,
// so that the caller can say which were left out and why.
std::vector<Sequence> LoadDataset(const DatasetOptions& options,
                                  std::vector<SkippedFolder>* skipped = nullptr);

// "<dataset>: skipped 2 folders that are no sequence: a (has rgb/ but no frames.json), b (...)".
std::string DescribeSkippedFolders(const std::string& dataset,
                                   const std::vector<SkippedFolder>& skipped);

const char* DatasetLayoutName(DatasetLayout layout);

}  // namespace rgbdbench::harness
