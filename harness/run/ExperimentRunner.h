// Running an experiment: plan the jobs (ExperimentPlan), skip those whose stored result is
// current, run the rest in parallel, write each result atomically.
#pragma once

#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "harness/config/ExperimentConfig.h"
#include "harness/plugin/PluginRegistry.h"
#include "harness/run/ExperimentPlan.h"
#include "harness/run/IsolatedJob.h"

namespace rgbdbench::harness {

struct RunOptions {
    std::optional<int> jobs;                               // overrides the config's "jobs"
    bool force = false;                                    // recompute every job
    std::vector<std::filesystem::path> dataset_overrides;  // replace the config's datasets
    std::optional<std::filesystem::path> output;           // overrides the config's "output"
    std::optional<Shard> shard;                            // run only slice K of N
    bool interactive_progress = false;                     // redraw a progress line (terminal)
    // Run each job in its own process (IsolatedJob.h): a crash, an abort or a hang fails that
    // job only. Each worker thread drives one child at a time.
    std::optional<IsolationOptions> isolation;
};

struct RunSummary {
    std::filesystem::path output;
    int jobs_total = 0;    // in this slice
    int jobs_skipped = 0;  // stored result was current
    int jobs_run = 0;
    int jobs_failed = 0;
    std::vector<std::string> failures;  // "<variant> on <dataset>/<sequence>: <error>"
};

RunSummary RunExperiment(const ExperimentConfig& config, const PluginRegistry& plugins,
                         const RunOptions& options, std::ostream& log);

}  // namespace rgbdbench::harness
