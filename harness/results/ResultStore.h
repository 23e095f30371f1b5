// Where a run's results live on disk, and reading/writing them atomically:
//   <root>/manifest.json                              the run: variants, sequences, ground truth
//   <root>/jobs/<variant id>/<dataset>/<sequence>.json one JobResult each
// Paths derive from the variant's identity, so every number is traceable to its inputs.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "harness/results/JobResult.h"
#include "harness/results/RunManifest.h"

namespace rgbdbench::harness {

class ResultStore {
public:
    explicit ResultStore(std::filesystem::path root) : root_(std::move(root)) {}

    const std::filesystem::path& Root() const { return root_; }
    std::filesystem::path JobPath(const std::string& variant_id, const std::string& dataset,
                                  const std::string& sequence) const;

    // nullopt when the file does not exist. A file that cannot be parsed is reported through
    // `problem` (and treated as absent) so that a resumed run recomputes it.
    std::optional<JobResult> ReadJob(const std::filesystem::path& path,
                                     std::string* problem = nullptr) const;
    void WriteJob(const std::filesystem::path& path, const JobResult& result) const;
    // The result in the slot of `variant` on `sequence` of the run `manifest` describes, only if
    // it is that job's result: a file copied in from another slot or another run (its variant,
    // tracker, parameters, dataset, sequence or experiment differ from the slot's), or edited so
    // that its job key no longer matches its content, gives nullopt with `problem` saying what
    // differs, exactly as an unreadable file does. nullopt without a problem: not run.
    std::optional<JobResult> ReadSlot(const RunManifest& manifest, const ManifestVariant& variant,
                                      const ManifestSequence& sequence,
                                      std::string* problem = nullptr) const;

    bool HasManifest() const;
    RunManifest ReadManifest() const;  // throws Error naming the file
    // Every run and every shard writes the manifest; several shards may do so at once. A stored
    // manifest identical to `manifest` is left untouched; one of another experiment (name)
    // is refused with an Error naming both, so that two experiments never mix in one folder;
    // any other readable one is replaced; one that is there but cannot be opened is refused.
    // A folder without manifest is written into only when it is empty
    // (or holds an interrupted run's jobs/, or a Slurm submission's slurm/ logs): else Error
    // naming what it holds, so that a run never overwrites files of a folder that is not a run
    // folder (its report/index.html, ...).
    void WriteManifest(const RunManifest& manifest) const;

private:
    void RefuseForeignFolder() const;

    std::filesystem::path root_;
};

}  // namespace rgbdbench::harness
