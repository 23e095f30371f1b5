// Loading a dataset folder of any known layout: a folder of sequences or a single sequence.
#pragma once

#include <vector>

#include "harness/dataset/DatasetOptions.h"
#include "harness/dataset/Sequence.h"

namespace rgbdbench::harness {

// Detects the layout when options.layout is kAuto, loads every (selected) sequence sorted by
// name, attaches categories from the sidecar and truncates to max_frames. Throws Error naming the
// folder when nothing recognisable is there or a selected sequence is missing.
std::vector<Sequence> LoadDataset(const DatasetOptions& options);

const char* DatasetLayoutName(DatasetLayout layout);

}  // namespace rgbdbench::harness
