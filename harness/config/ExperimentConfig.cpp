#include "harness/config/ExperimentConfig.h"

#include <algorithm>
#include <fstream>

#include "harness/common/Error.h"
#include "harness/common/JsonFile.h"
#include "harness/common/JsonReader.h"
#include "harness/eval/PublishedResults.h"
#include "harness/synth/Suite.h"
#include "metrics/MetricProfile.h"

namespace rgbdbench::harness {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

fs::path Resolve(const fs::path& base, const std::string& value) {
    fs::path path(value);
    return path.is_absolute() ? path : (base / path).lexically_normal();
}

void CheckNameLength(const JsonObjectReader& reader, const std::string& key,
                     const std::string& name) {
    if (name.size() > kMaxNameLength)
        throw Error(reader.ErrorPrefix(key) + "is " + std::to_string(name.size()) +
                    " characters long; names become file names and may have at most " +
                    std::to_string(kMaxNameLength));
}

// Names that become file or folder names (the experiment's run folder, a dataset's and a
// tracker variant's folders under jobs/) must be one path component that stays inside its
// parent and fits a file system's name limit, whatever characters display names may hold.
void CheckFileName(const JsonObjectReader& reader, const std::string& key,
                   const std::string& name) {
    if (name.empty()) throw Error(reader.ErrorPrefix(key) + "must not be empty");
    CheckNameLength(reader, key, name);
    if (name == "." || name == ".." || name.find('/') != std::string::npos ||
        name.find('\0') != std::string::npos)
        throw Error(reader.ErrorPrefix(key) + "'" + name +
                    "' is not a single folder name (no '/', not '.' or '..')");
}

template <class Enum>
Enum ReadChoice(JsonObjectReader& reader, const std::string& key, Enum fallback,
                const std::vector<std::pair<std::string, Enum>>& choices) {
    if (!reader.Has(key)) {
        reader.OptionalValue(key);
        return fallback;
    }
    const std::string value = reader.Required<std::string>(key);
    std::string names;
    for (const auto& [name, choice] : choices) {
        if (name == value) return choice;
        names += (names.empty() ? "" : ", ") + name;
    }
    throw Error(reader.ErrorPrefix(key) + "'" + value + "' is not one of: " + names);
}

Intrinsics ReadIntrinsics(JsonObjectReader reader) {
    Intrinsics k;
    k.fx = reader.Required<double>("fx");
    k.fy = reader.Required<double>("fy");
    k.cx = reader.Required<double>("cx");
    k.cy = reader.Required<double>("cy");
    reader.Finish();
    if (!(k.fx > 0) || !(k.fy > 0))
        throw Error(reader.ErrorPrefix("fx") + "focal lengths must be > 0");
    return k;
}

DatasetConfig ReadDataset(JsonObjectReader reader, const fs::path& base, const std::string& where,
                          const std::string& path) {
    DatasetConfig config;
    config.where = where + ": " + path;
    DatasetOptions& o = config.options;
    o.path = Resolve(base, reader.Required<std::string>("path"));
    config.name = reader.Optional<std::string>("name", DefaultDatasetName(o.path));
    CheckFileName(reader, "name", config.name);
    config.hint = reader.Optional<std::string>("hint", "");
    o.layout = ReadChoice(reader, "layout", DatasetLayout::kAuto,
                          {{"auto", DatasetLayout::kAuto},
                           {"ptb", DatasetLayout::kPtb},
                           {"stc", DatasetLayout::kStc},
                           {"vot", DatasetLayout::kVot}});
    o.depth = ReadChoice(reader, "depth", DepthSource::kAuto,
                         {{"auto", DepthSource::kAuto},
                          {"raw", DepthSource::kRaw},
                          {"corrected", DepthSource::kCorrected}});
    o.sequences = reader.Optional<std::vector<std::string>>("sequences", {});
    o.max_frames = reader.Optional<int>("max_frames", 0);
    if (o.max_frames < 0) throw Error(reader.ErrorPrefix("max_frames") + "must be >= 0");
    if (reader.Has("ground_truth")) {
        JsonObjectReader gt = reader.Object("ground_truth");
        o.ground_truth_dir = Resolve(base, gt.Required<std::string>("dir"));
        o.ground_truth_format =
            ReadChoice(gt, "format", BoxFormat::kXYWH,
                       {{"xywh", BoxFormat::kXYWH}, {"x1y1x2y2", BoxFormat::kX1Y1X2Y2}});
        o.ground_truth_note = gt.Optional<std::string>("note", "");
        gt.Finish();
    } else {
        reader.OptionalValue("ground_truth");
    }
    if (reader.Has("categories")) {
        o.categories_file = Resolve(base, reader.Required<std::string>("categories"));
    } else {
        reader.OptionalValue("categories");
    }
    if (reader.Has("intrinsics")) o.intrinsics = ReadIntrinsics(reader.Object("intrinsics"));
    else reader.OptionalValue("intrinsics");
    if (reader.Has("synthesize")) {
        JsonObjectReader synth = reader.Object("synthesize");
        SynthesisConfig s;
        s.suite = synth.Optional<std::string>("suite", s.suite);
        const std::vector<std::string> suites = synth::SuiteNames();
        if (std::find(suites.begin(), suites.end(), s.suite) == suites.end()) {
            std::string known;
            for (const std::string& name : suites) known += (known.empty() ? "" : ", ") + name;
            throw Error(synth.ErrorPrefix("suite") + "'" + s.suite + "' is not one of: " + known);
        }
        const int seed = synth.Optional<int>("seed", static_cast<int>(s.seed));
        if (seed < 0) throw Error(synth.ErrorPrefix("seed") + "must be >= 0");
        s.seed = static_cast<uint32_t>(seed);
        s.exact_depth = synth.Optional<bool>("exact_depth", s.exact_depth);
        synth.Finish();
        config.synthesize = s;
    } else {
        reader.OptionalValue("synthesize");
    }
    reader.Finish();
    return config;
}

// Tracker parameters named *_path hold file paths: relative ones are resolved against the config
// file's folder like every other path in a config, so a plugin never depends on the working
// directory. Empty strings stay empty (no file).
json ResolvePathParameter(const std::string& key, const json& value, const fs::path& base) {
    const std::string suffix = "_path";
    const bool is_path = key.size() > suffix.size() &&
                         key.compare(key.size() - suffix.size(), suffix.size(), suffix) == 0;
    if (!is_path || !value.is_string() || value.get<std::string>().empty()) return value;
    return Resolve(base, value.get<std::string>()).string();
}

// "sweep": [{"name": "OTR-VS", "parameters": {"view_specific": false}}, ...]: explicit points,
// for variants that are not a grid (an ablation). A point may not repeat a key the entry's own
// "parameters" set: the entry holds what all points share.
std::vector<SweepPoint> ReadSweepPoints(const json& sweep, const JsonObjectReader& tracker,
                                        const json& shared, const fs::path& base) {
    if (sweep.empty()) throw Error(tracker.ErrorPrefix("sweep") + "expected a non-empty array");
    std::vector<SweepPoint> points;
    for (size_t i = 0; i < sweep.size(); ++i) {
        SweepPoint point;
        point.json_path = tracker.PathOf("sweep") + "[" + std::to_string(i) + "]";
        JsonObjectReader reader(sweep[i], tracker.Where(), point.json_path);
        point.name = reader.Optional<std::string>("name", "");
        CheckNameLength(reader, "name", point.name);
        if (const json* parameters = reader.OptionalValue("parameters")) {
            if (!parameters->is_object())
                throw Error(reader.ErrorPrefix("parameters") + "expected an object, found " +
                            JsonTypeName(*parameters));
            for (const auto& [key, value] : parameters->items()) {
                if (shared.contains(key))
                    throw Error(reader.ErrorPrefix("parameters") + key +
                                ": is both set in the entry's parameters and in a sweep point");
                point.parameters[key] = ResolvePathParameter(key, value, base);
            }
        }
        reader.Finish();
        points.push_back(std::move(point));
    }
    return points;
}

TrackerConfig ReadTracker(JsonObjectReader reader, const std::string& path, const fs::path& base) {
    TrackerConfig config;
    config.json_path = path;
    config.plugin = reader.Required<std::string>("plugin");
    config.type = reader.Required<std::string>("type");
    config.name = reader.Optional<std::string>("name", config.plugin + "/" + config.type);
    CheckNameLength(reader, "name", config.name);
    if (const json* parameters = reader.OptionalValue("parameters")) {
        if (!parameters->is_object())
            throw Error(reader.ErrorPrefix("parameters") + "expected an object, found " +
                        JsonTypeName(*parameters));
        for (const auto& [key, value] : parameters->items())
            config.parameters[key] = ResolvePathParameter(key, value, base);
    }
    if (const json* sweep = reader.OptionalValue("sweep")) {
        if (sweep->is_array()) {
            config.points = ReadSweepPoints(*sweep, reader, config.parameters, base);
        } else if (sweep->is_object()) {
            for (const auto& [key, values] : sweep->items()) {
                const std::string where = reader.ErrorPrefix("sweep") + key + ": ";
                if (!values.is_array() || values.empty())
                    throw Error(where + "expected a non-empty array of values");
                if (config.parameters.contains(key))
                    throw Error(where + "is both set in parameters and swept");
                for (const json& value : values)
                    config.sweep[key].push_back(ResolvePathParameter(key, value, base));
            }
        } else {
            throw Error(reader.ErrorPrefix("sweep") +
                        "expected an object {\"parameter\": [values]} (a grid) or an array of "
                        "points [{\"name\": ..., \"parameters\": {...}}], found " +
                        JsonTypeName(*sweep));
        }
    }
    reader.Finish();
    return config;
}

}  // namespace

std::size_t VariantCount(const TrackerConfig& tracker) {
    if (!tracker.points.empty()) return tracker.points.size();
    std::size_t count = 1;
    for (const auto& [key, values] : tracker.sweep)
        count = std::min(count * values.size(), kMaxVariants + 1);
    return count;
}

std::string DefaultDatasetName(const fs::path& folder) {
    const fs::path normal = folder.lexically_normal();
    return (normal.has_filename() ? normal : normal.parent_path()).filename().string();
}

ExperimentConfig ParseExperimentConfig(const json& document, const fs::path& source) {
    const std::string where = source.string();
    const fs::path base = source.has_parent_path() ? source.parent_path() : fs::path(".");
    JsonObjectReader reader(document, where, "");
    ExperimentConfig config;
    config.source = source;
    config.name = reader.Required<std::string>("name");
    CheckFileName(reader, "name", config.name);
    config.description = reader.Optional<std::string>("description", "");

    const json& datasets = reader.RequiredValue("datasets");
    if (!datasets.is_array() || datasets.empty())
        throw Error(reader.ErrorPrefix("datasets") + "expected a non-empty array");
    for (size_t i = 0; i < datasets.size(); ++i) {
        const std::string path = "datasets[" + std::to_string(i) + "]";
        config.datasets.push_back(
            ReadDataset(JsonObjectReader(datasets[i], where, path), base, where, path));
    }

    const json& trackers = reader.RequiredValue("trackers");
    if (!trackers.is_array() || trackers.empty())
        throw Error(reader.ErrorPrefix("trackers") + "expected a non-empty array");
    std::size_t variants = 0;
    for (size_t i = 0; i < trackers.size(); ++i) {
        const std::string path = "trackers[" + std::to_string(i) + "]";
        config.trackers.push_back(
            ReadTracker(JsonObjectReader(trackers[i], where, path), path, base));
        std::string grid;
        for (const auto& [key, values] : config.trackers.back().sweep)
            grid += (grid.empty() ? " (" : " x ") + std::to_string(values.size());
        variants += VariantCount(config.trackers.back());
        if (variants > kMaxVariants)
            throw Error(where + ": " + path + ".sweep: the config declares more than " +
                        std::to_string(kMaxVariants) + " tracker variants" +
                        (grid.empty() ? "" : grid + " in this entry's grid)") +
                        "; that is the limit per config: split the sweep over several configs");
    }

    config.profiles = reader.Optional<std::vector<std::string>>("profiles", config.profiles);
    for (size_t i = 0; i < config.profiles.size(); ++i) {
        try {
            metrics::GetMetricProfile(config.profiles[i]);
        } catch (const std::exception& e) {
            throw Error(where + ": profiles[" + std::to_string(i) + "]: " + e.what());
        }
    }
    const auto published = reader.Optional<std::vector<std::string>>("published", {});
    for (size_t i = 0; i < published.size(); ++i) {
        const std::string path = "published[" + std::to_string(i) + "]";
        try {
            PublishedReference reference = ParsePublishedReference(published[i]);
            reference.file = Resolve(base, reference.file.string());
            // Read now, so that a misspelt table id stops the run before its jobs, not after.
            ReadPublishedTable(reference);
            config.published.push_back(reference.file.string() + "#" + reference.table);
        } catch (const Error& e) {
            throw Error(where + ": " + path + ": " + e.what());
        }
    }
    config.output = reader.Has("output") ? Resolve(base, reader.Required<std::string>("output"))
                                         : fs::path("results") / config.name;
    if (!reader.Has("output")) reader.OptionalValue("output");
    config.jobs = reader.Optional<int>("jobs", config.jobs);
    if (config.jobs < 1) throw Error(reader.ErrorPrefix("jobs") + "must be >= 1");
    config.read_ahead_frames = reader.Optional<int>("read_ahead_frames", config.read_ahead_frames);
    if (config.read_ahead_frames < 1)
        throw Error(reader.ErrorPrefix("read_ahead_frames") + "must be >= 1");
    config.isolate = reader.Optional<bool>("isolate", config.isolate);
    config.frame_timeout_s = reader.Optional<double>("frame_timeout_s", config.frame_timeout_s);
    if (!(config.frame_timeout_s >= 0))
        throw Error(reader.ErrorPrefix("frame_timeout_s") + "must be >= 0 (0: no limit)");
    reader.Finish();
    return config;
}

void CheckDatasetFolders(const DatasetConfig& dataset) {
    const DatasetOptions& o = dataset.options;
    if (!fs::is_directory(o.path))
        throw Error(dataset.where + ".path: dataset folder " + o.path.string() + " does not exist" +
                    (dataset.hint.empty() ? "" : " (" + dataset.hint + ")"));
    if (!o.ground_truth_dir.empty() && !fs::is_directory(o.ground_truth_dir))
        throw Error(dataset.where + ".ground_truth.dir: " + o.ground_truth_dir.string() +
                    " does not exist" + (dataset.hint.empty() ? "" : " (" + dataset.hint + ")"));
    if (!o.categories_file.empty() && !fs::is_regular_file(o.categories_file))
        throw Error(dataset.where + ".categories: " + o.categories_file.string() +
                    " does not exist");
}

ExperimentConfig ReadExperimentConfig(const fs::path& file) {
    return ParseExperimentConfig(ReadJsonFile(file, "config"), file);
}

}  // namespace rgbdbench::harness
