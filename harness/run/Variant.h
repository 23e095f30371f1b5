// A tracker variant: one plugin tracker type with one complete parameter set. Sweeps expand one
// tracker entry of a config into several variants.
#pragma once

#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "harness/config/ExperimentConfig.h"
#include "harness/plugin/Plugin.h"
#include "harness/plugin/PluginRegistry.h"

namespace rgbdbench::harness {

struct Variant {
    std::string name;  // display name: "CSRT", or "CSRT[padding=2,lr=0.1]" for a sweep point
    std::string id;    // file-system-safe form of name, used in result paths
    std::shared_ptr<const Plugin> plugin;
    std::string tracker_type;
    nlohmann::json parameters;  // effective parameters: plugin defaults with overrides applied
    nlohmann::json overrides;   // what the config set (including the sweep point)
};

// Validates every override and sweep key against the tracker type's declared defaults (unknown
// parameter or a value of another JSON type is an Error naming the config's JSON path), expands
// sweeps in key order, and rejects two variants with the same name.
std::vector<Variant> ExpandVariants(const ExperimentConfig& config, const PluginRegistry& plugins);

// The parameters one job hands its tracker: the variant's, with "{variant}", "{dataset}" and
// "{sequence}" in string values replaced by the variant's id, the dataset's and the sequence's
// name (e.g. "export_model_path": "models/{variant}/{sequence}.ply" writes one file per job).
// Throws Error naming the parameter for any other "{...}" so that a typo is not a file name.
nlohmann::json JobParameters(const Variant& variant, const std::string& dataset,
                             const std::string& sequence);

// "CSRT[padding=2]" -> "CSRT_padding-2_": letters, digits, '-', '_', '.' only.
std::string SafeFileName(const std::string& name);

}  // namespace rgbdbench::harness
