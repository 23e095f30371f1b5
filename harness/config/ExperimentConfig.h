// An experiment as data: which datasets, which trackers (with parameters and sweeps), which
// metric profiles, where results go. Read from JSON by ReadExperimentConfig; docs/configs.md
// documents every key.
#pragma once

#include <cstddef>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "harness/dataset/DatasetOptions.h"

namespace rgbdbench::harness {

// The longest experiment, dataset and tracker variant name, in bytes: each names a folder
// (results/<experiment>/jobs/<variant>/<dataset>/), and file systems allow 255 per name.
constexpr std::size_t kMaxNameLength = 200;

// The most tracker variants one config may declare (all entries, all sweep points together).
// Checked before a sweep is expanded: a 1000 x 1000 grid is refused when the config is read,
// not after it has filled the memory.
constexpr std::size_t kMaxVariants = 10000;

// A dataset rendered by the harness itself (harness/synth/): `run` renders the suite into the
// dataset's path when it is missing or stale (its stamp names another generator version, suite
// or seed) and reuses it otherwise.
struct SynthesisConfig {
    std::string suite = "default";  // synth::SuiteNames()
    uint32_t seed = 1;
    bool exact_depth = false;  // synth::ExactDepthParams(): no Kinect noise (`synth --exact-depth`)
};

struct DatasetConfig {
    std::string name;  // label in results paths and tables; default: the folder name
    DatasetOptions options;
    std::optional<SynthesisConfig> synthesize;  // render into options.path before loading
    std::string hint;   // appended to the error when the folder is missing (where to get it)
    std::string where;  // "<file>: datasets[i]", for messages about this entry
};

// One explicit point of a list sweep: a named parameter set, e.g. an ablation variant.
struct SweepPoint {
    std::string name;  // variant display name; empty: "<tracker name>[k1=v1,...]"
    nlohmann::json parameters = nlohmann::json::object();  // on top of the entry's parameters
    std::string json_path;                                 // e.g. "trackers[2].sweep[1]"
};

struct TrackerConfig {
    std::string name;    // display name; default "<plugin>/<type>"
    std::string plugin;  // declared plugin name, or a path to the library
    std::string type;    // tracker type within the plugin
    nlohmann::json parameters = nlohmann::json::object();  // overrides of the plugin defaults
    // Grid sweep ("sweep": {...}): parameter -> values; one variant per combination.
    std::map<std::string, std::vector<nlohmann::json>> sweep;
    // List sweep ("sweep": [...]): one variant per point. At most one of sweep / points is set.
    std::vector<SweepPoint> points;
    std::string json_path;  // e.g. "trackers[2]", for messages about this entry
};

struct ExperimentConfig {
    std::string name;
    std::string description;
    std::vector<DatasetConfig> datasets;
    std::vector<TrackerConfig> trackers;
    std::vector<std::string> profiles{"ptb", "stc"};
    // Published tables shown beside ours in the report, "FILE#TABLE" with FILE resolved against
    // the config file (harness/eval/PublishedResults.h).
    std::vector<std::string> published;
    std::filesystem::path output;  // default results/<name>
    int jobs = 1;                  // parallel jobs
    int read_ahead_frames = 8;     // frames decoded ahead of the tracker
    bool isolate = false;          // each job in its own process (`run --isolate`)
    double frame_timeout_s = 300;  // isolated jobs: per-frame limit, 0 none (`--frame-timeout`)
    std::filesystem::path source;  // the config file
};

// The number of variants a tracker entry declares: 1, a list sweep's points, or the product of
// a grid's value counts (saturating just above kMaxVariants, so that it cannot overflow).
std::size_t VariantCount(const TrackerConfig& tracker);

// A dataset's name when its entry gives none: its folder's name ("data/ptb/" -> "ptb").
std::string DefaultDatasetName(const std::filesystem::path& folder);

// Relative paths inside the file are resolved against the file's folder. Throws Error naming the
// file and JSON path for unknown keys, wrong types, bad values and missing dataset folders.
ExperimentConfig ReadExperimentConfig(const std::filesystem::path& file);
ExperimentConfig ParseExperimentConfig(const nlohmann::json& document,
                                       const std::filesystem::path& source);

// Folders are checked when the datasets are used, not when the config is read, so that
// `run --dataset` can replace datasets that are absent on this machine.
void CheckDatasetFolders(const DatasetConfig& dataset);

}  // namespace rgbdbench::harness
