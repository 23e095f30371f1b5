// Attaching ground truth to a sequence: finding the file, reading it, checking it covers every
// frame. Shared by the dataset layouts.
#pragma once

#include <filesystem>
#include <vector>

#include "harness/dataset/DatasetOptions.h"
#include "harness/dataset/Sequence.h"

namespace rgbdbench::harness {

// Candidate files in priority order: `own` (the layout's own file names inside the sequence
// folder, read as x,y,w,h), then options.ground_truth_dir/<name>.txt and GT_<name>.txt (read in
// options.ground_truth_format, with options.ground_truth_note). The first existing file wins.
// Fills sequence.ground_truth / ground_truth_file / ground_truth_note; leaves them empty when no
// file exists. Throws Error naming the file when its length differs from the frame count.
void AttachGroundTruth(Sequence& sequence, const std::vector<std::filesystem::path>& own,
                       const DatasetOptions& options);

}  // namespace rgbdbench::harness
