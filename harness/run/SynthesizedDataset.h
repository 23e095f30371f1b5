// Rendering a config's "synthesize" dataset (harness/synth/) before a run loads it: the config
// only says which suite and seed; running is what renders.
#pragma once

#include <ostream>

#include "harness/config/ExperimentConfig.h"

namespace rgbdbench::harness {

// Renders a "synthesize" dataset into its path unless the rendering there is current; does
// nothing for other datasets. Returns true when it rendered. Throws Error naming the dataset's
// JSON path ("<file>: datasets[i].synthesize: ...") when rendering fails.
bool PrepareSynthesizedDataset(const DatasetConfig& dataset, std::ostream& log);

}  // namespace rgbdbench::harness
