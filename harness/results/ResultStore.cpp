#include "harness/results/ResultStore.h"

#include <cerrno>
#include <fstream>
#include <iterator>

#include "harness/common/AtomicFile.h"
#include "harness/common/Error.h"
#include "harness/common/JsonFile.h"
#include "harness/results/JobKey.h"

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

namespace {

// The manifest records a variant's parameters before "{variant}", "{dataset}" and "{sequence}"
// are filled in per job: a string holding a placeholder matches any string.
bool SameParameters(const json& stored, const json& declared) {
    if (!stored.is_object() || !declared.is_object() || stored.size() != declared.size())
        return false;
    for (const auto& [key, value] : declared.items()) {
        const auto found = stored.find(key);
        if (found == stored.end()) return false;
        const bool placeholder =
            value.is_string() && value.get<std::string>().find('{') != std::string::npos;
        if (placeholder ? !found->is_string() : *found != value) return false;
    }
    return true;
}

// "" when `job` is the result of this slot, else what differs.
std::string SlotMismatch(const JobResult& job, const RunManifest& manifest,
                         const ManifestVariant& variant, const ManifestSequence& sequence) {
    auto differs = [](const std::string& what, const std::string& stored, const std::string& slot) {
        return "the stored result is of " + what + " '" + stored + "', this slot's is '" + slot +
               "' (a file copied from elsewhere?)";
    };
    if (job.variant != variant.name) return differs("variant", job.variant, variant.name);
    if (job.dataset != sequence.dataset || job.sequence != sequence.name)
        return differs("sequence", job.dataset + "/" + job.sequence,
                       sequence.dataset + "/" + sequence.name);
    if (job.experiment != manifest.experiment)
        return differs("experiment", job.experiment, manifest.experiment);
    if (job.plugin != variant.plugin || job.tracker_type != variant.tracker_type)
        return differs("tracker", job.plugin + "/" + job.tracker_type,
                       variant.plugin + "/" + variant.tracker_type);
    if (job.sequence_fingerprint != sequence.fingerprint)
        return "the stored result was run on other data (sequence fingerprint " +
               job.sequence_fingerprint + ", the run's " + sequence.fingerprint + ")";
    if (!SameParameters(job.parameters, variant.parameters))
        return "the stored result was run with other parameters than variant '" + variant.name +
               "' has in this run";
    if (ComputeJobKey(job.plugin_hash, job.tracker_type, job.parameters,
                      job.sequence_fingerprint) != job.job_key)
        return "the stored result's job key does not match its content (the file was edited)";
    return "";
}

}  // namespace

std::optional<JobResult> ResultStore::ReadSlot(const RunManifest& manifest,
                                               const ManifestVariant& variant,
                                               const ManifestSequence& sequence,
                                               std::string* problem) const {
    const fs::path path = JobPath(variant.id, sequence.dataset, sequence.name);
    std::optional<JobResult> job = ReadJob(path, problem);
    if (!job) return job;
    const std::string mismatch = SlotMismatch(*job, manifest, variant, sequence);
    if (mismatch.empty()) return job;
    if (problem) *problem = path.string() + ": " + mismatch;
    return std::nullopt;
}

void ResultStore::WriteJob(const fs::path& path, const JobResult& result) const {
    WriteFileAtomically(path, ToJson(result).dump() + "\n");
}

bool ResultStore::HasManifest() const { return fs::is_regular_file(root_ / "manifest.json"); }

RunManifest ResultStore::ReadManifest() const {
    const fs::path path = root_ / "manifest.json";
    if (!fs::exists(path))
        throw Error(root_.string() +
                    ": not a run folder (no manifest.json; run `rgbdbench run` first, "
                    "or pass --gt to evaluate a folder of result files)");
    return RunManifestFromJson(ReadJsonFile(path), path.string());
}

void ResultStore::RefuseForeignFolder() const {
    std::error_code ec;
    if (!fs::is_directory(root_, ec)) return;
    std::string foreign;
    int count = 0;
    for (const auto& entry : fs::directory_iterator(root_, ec)) {
        const std::string name = entry.path().filename().string();
        // A run's first write is its manifest; jobs/ and a temporary manifest come from a run
        // interrupted around it (or from a sibling shard writing it at this moment).
        if (name == "jobs" || name.rfind("manifest.json.tmp.", 0) == 0) continue;
        // A sibling shard renamed its manifest into place since the caller found none (and may
        // have written more since): the caller opens it again and compares it like any stored
        // one, or refuses it when it cannot be opened.
        if (name == "manifest.json") return;
        // scripts/slurm/submit.sh has Slurm write the shards' logs into slurm/ before any
        // shard writes the manifest.
        if (name == "slurm" && entry.is_directory(ec)) continue;
        if (++count <= 3) foreign += (foreign.empty() ? "" : ", ") + name;
    }
    if (count == 0) return;
    if (count > 3) foreign += " and " + std::to_string(count - 3) + " more";
    throw Error(root_.string() + ": is not a run folder (no manifest.json) and not empty (" +
                foreign +
                "): a run writes its results and report/ there and would overwrite what is not "
                "its own; give it a new or empty folder (--out or \"output\")");
}

void ResultStore::WriteManifest(const RunManifest& manifest) const {
    const fs::path path = root_ / "manifest.json";
    const std::string text = ToJson(manifest).dump(1) + "\n";
    // Opens the stored manifest: false when there is none, an Error when one is there but cannot
    // be opened (permissions, a dangling link: whose folder this is cannot be told, so it is
    // never replaced). Not there on opening but there just after: a sibling shard renamed its
    // manifest into place in between, so it is opened again.
    std::ifstream in;
    const auto open_stored = [&] {
        int why = 0;
        for (int attempt = 0; attempt < 3; ++attempt) {
            in.open(path, std::ios::binary);
            if (in) return true;
            why = errno;
            std::error_code ec;
            if (fs::symlink_status(path, ec).type() == fs::file_type::not_found) return false;
            if (why != ENOENT) break;
        }
        throw Error(path.string() + ": cannot be read (" + ErrnoText(why) +
                    "), so the run cannot tell whose folder this is; make it readable or give "
                    "the run another output folder (--out)");
    };
    if (!open_stored()) {
        RefuseForeignFolder();
        open_stored();  // written by a sibling shard meanwhile, or still none
    }
    if (in) {
        const std::string stored{std::istreambuf_iterator<char>(in),
                                 std::istreambuf_iterator<char>()};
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
