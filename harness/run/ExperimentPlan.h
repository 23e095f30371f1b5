// The job list of an experiment: every (tracker variant x sequence), in a fixed order, each with
// its key and whether a current result is already stored. `run` executes it, `plan` prints it,
// and --shard K/N takes every N-th job starting at K, so that N processes (a Slurm job array)
// split one experiment without talking to each other.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "harness/config/ExperimentConfig.h"
#include "harness/plugin/PluginRegistry.h"
#include "harness/results/RunManifest.h"
#include "harness/run/Job.h"
#include "harness/run/Variant.h"

namespace rgbdbench::harness {

// Slice K of N (0 <= K < N) of the job list: jobs whose position j satisfies j % N == K. The
// positions depend only on the config and the data, so slices are stable across re-runs.
struct Shard {
    int index = 0;
    int count = 1;
};

// "K/N" -> Shard; throws Error for anything else.
Shard ParseShard(const std::string& text);

struct PlanOptions {
    std::vector<std::filesystem::path> dataset_overrides;  // replace the config's datasets
    std::optional<std::filesystem::path> output;           // overrides the config's "output"
    std::optional<Shard> shard;
    bool force = false;  // treat every stored result as stale
    // Plan the job at this position only (an isolated job's own process): the other sequences
    // are not fingerprinted and the manifest stays empty.
    std::optional<int> only_position;
};

struct LoadedDataset {
    std::string name;
    std::vector<Sequence> sequences;
};

struct PlannedJob {
    Job job;
    int position = 0;            // in the full (unsharded) job list
    bool done = false;           // a current result is stored (and not --force)
    std::string stored_problem;  // a stored file that could not be read (it is recomputed)
};

// Invariant: jobs point into variants and datasets, which never change after planning (the plan
// is handed around by unique_ptr and never copied).
struct ExperimentPlan {
    std::filesystem::path output;
    std::vector<Variant> variants;
    std::vector<LoadedDataset> datasets;
    int total_jobs = 0;            // before sharding
    std::vector<PlannedJob> jobs;  // this shard's jobs
    RunManifest manifest;

    int DoneCount() const;
};

// The datasets a run will use: the config's, or --dataset folders (layout auto-detected).
std::vector<DatasetConfig> EffectiveDatasets(const ExperimentConfig& config,
                                             const std::vector<std::filesystem::path>& overrides);

// Loads plugins' variants and the datasets (rendering synthesized ones when needed), and reads
// the stored results to mark finished jobs.
std::unique_ptr<ExperimentPlan> PlanExperiment(const ExperimentConfig& config,
                                               const PluginRegistry& plugins,
                                               const PlanOptions& options, std::ostream& log);

// One line per job: position, shard, state, variant, dataset/sequence, frames; then totals.
void PrintPlan(const ExperimentPlan& plan, std::ostream& out);
nlohmann::json PlanToJson(const ExperimentPlan& plan);

}  // namespace rgbdbench::harness
