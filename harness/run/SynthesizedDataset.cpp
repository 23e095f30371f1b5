#include "harness/run/SynthesizedDataset.h"

#include <exception>

#include "harness/common/Error.h"
#include "harness/synth/SuiteWriter.h"

namespace rgbdbench::harness {

bool PrepareSynthesizedDataset(const DatasetConfig& dataset, std::ostream& log) {
    if (!dataset.synthesize) return false;
    synth::SynthParams params;
    params.seed = dataset.synthesize->seed;
    if (dataset.synthesize->exact_depth) params.depth = synth::ExactDepthParams();
    try {
        return synth::EnsureSynthesizedSuite(dataset.options.path, dataset.synthesize->suite,
                                             params, log);
    } catch (const std::exception& e) {
        throw Error(dataset.where + ".synthesize: " + e.what());
    }
}

}  // namespace rgbdbench::harness
