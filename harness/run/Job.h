// One unit of work: a tracker variant on a sequence, with the key that decides whether a stored
// result can be reused.
#pragma once

#include <filesystem>
#include <string>

#include "harness/dataset/Sequence.h"
#include "harness/run/Variant.h"

namespace rgbdbench::harness {

struct Job {
    const Variant* variant = nullptr;
    const Sequence* sequence = nullptr;
    std::string experiment;
    std::string dataset;
    std::string sequence_fingerprint;
    nlohmann::json parameters;  // JobParameters(*variant, dataset, sequence->name)
    std::string key;
    std::filesystem::path result_path;
};

}  // namespace rgbdbench::harness
