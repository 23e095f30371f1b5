// Attaching ground truth to a sequence: finding the file, reading it, checking it covers every
// frame. Shared by the dataset layouts.
#pragma once

#include <filesystem>
#include <vector>

#include "harness/dataset/DatasetOptions.h"
#include "harness/dataset/Sequence.h"

namespace rgbdbench::harness {

// With options.ground_truth_dir set, the candidates are <dir>/<name>.txt and GT_<name>.txt (read
// in options.ground_truth_format, with options.ground_truth_note): the override always wins over
// the sequence's own file, and a sequence it has no file for is an Error. Otherwise `own` (the
// layout's own file names inside the sequence folder, read as x,y,w,h), in priority order. The
// first existing file is read. Fills sequence.ground_truth / ground_truth_file /
// ground_truth_note; leaves them empty when no file exists. Throws Error naming the file when
// its length differs from the frame count.
void AttachGroundTruth(Sequence& sequence, const std::vector<std::filesystem::path>& own,
                       const DatasetOptions& options);

}  // namespace rgbdbench::harness
