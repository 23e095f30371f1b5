#include "harness/results/ResultStore.h"

#include <fstream>
#include <iterator>

#include "harness/common/AtomicFile.h"
#include "harness/common/Error.h"
#include "harness/common/JsonFile.h"

namespace rgbdbench::harness {

namespace fs = std::filesystem;
using nlohmann::json;

fs::path ResultStore::JobPath(const std::string& variant_id, const std::string& dataset,
                              const std::string& sequence) const {
    return root_ / "jobs" / variant_id / dataset / (sequence + ".json");
}

std::optional<JobResult> ResultStore::ReadJob(const fs::path& path, std::string* problem) const {
    if (!fs::exists(path)) return std::nullopt;
    try {
        return JobResultFromJson(ReadJsonFile(path), path.string());
    } catch (const Error& e) {
        if (problem) *problem = e.what();
        return std::nullopt;
    }
}

void ResultStore::WriteJob(const fs::path& path, const JobResult& result) const {
    WriteFileAtomically(path, ToJson(result).dump() + "\n");
}

bool ResultStore::HasManifest() const { return fs::is_regular_file(root_ / "manifest.json"); }

RunManifest ResultStore::ReadManifest() const {
    const fs::path path = root_ / "manifest.json";
    if (!fs::exists(path))
        throw Error(root_.string() + ": not a run folder (no manifest.json; run `rgbdbench run` first, "
                                     "or pass --gt to evaluate a folder of result files)");
    return RunManifestFromJson(ReadJsonFile(path), path.string());
}

void ResultStore::WriteManifest(const RunManifest& manifest) const {
    const fs::path path = root_ / "manifest.json";
    const std::string text = ToJson(manifest).dump(1) + "\n";
    std::ifstream in(path, std::ios::binary);
    if (in) {
        const std::string stored{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
        // A sibling shard of the same sweep wrote it: leave it, so that the N shards of a job
        // array do not rewrite one file under each other's readers.
        if (stored == text) return;
        // An unreadable manifest is replaced, as is one of this experiment from an earlier
        // version of its config (trackers added, data changed): the run now describes the config.
        // Only its experiment name matters here, whatever else it holds (an older format too).
        const json document = json::parse(stored, nullptr, false);
        const auto text_of = [&](const char* key) {
            const auto it = document.is_object() ? document.find(key) : document.end();
            return it != document.end() && it->is_string() ? it->get<std::string>() : std::string();
        };
        const std::string previous = text_of("experiment");
        if (!previous.empty() && previous != manifest.experiment)
            throw Error(path.string() + ": this folder holds experiment '" + previous + "' (" +
                        text_of("config_file") + "), not '" + manifest.experiment + "' (" +
                        manifest.config_file +
                        "): give this run another output folder (--out), or remove that one");
    }
    WriteFileAtomically(path, text);
}

}  // namespace rgbdbench::harness
