#include "harness/results/ResultStore.h"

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
    WriteFileAtomically(root_ / "manifest.json", ToJson(manifest).dump(1) + "\n");
}

}  // namespace rgbdbench::harness
