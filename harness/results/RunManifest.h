// The record of a run that evaluation needs besides the job files: the variants, and every
// sequence with the ground truth and categories it was run with.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "metrics/Box.h"

namespace rgbdbench::harness {

struct ManifestVariant {
    std::string name, id, plugin, plugin_version, tracker_type;
    nlohmann::json parameters;
};

struct ManifestSequence {
    std::string dataset, name, fingerprint;
    int frames = 0;
    std::vector<metrics::MaybeBox> ground_truth;  // empty when the sequence has none
    std::string ground_truth_file, ground_truth_note;
    std::vector<std::string> categories;
    metrics::ImageSize image_size;  // 0 x 0 in manifests written before it was recorded
};

struct RunManifest {
    std::string experiment, description, config_file;
    std::vector<std::string> profiles;
    // Published tables the config asked for, "FILE#TABLE" with FILE absolute (older manifests:
    // none); `report` shows them like `run` does.
    std::vector<std::string> published;
    std::vector<ManifestVariant> variants;
    std::vector<ManifestSequence> sequences;
};

// The name a sequence is scored, shown and submitted under: its own, or "dataset/name" when
// another dataset of the run has a sequence of the same name (a suite rendered at two seeds).
std::string SequenceLabel(const ManifestSequence& sequence, const RunManifest& manifest);

nlohmann::json ToJson(const RunManifest& manifest);
RunManifest RunManifestFromJson(const nlohmann::json& document, const std::string& where);

}  // namespace rgbdbench::harness
