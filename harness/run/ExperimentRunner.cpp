#include "harness/run/ExperimentRunner.h"

#include <algorithm>
#include <atomic>
#include <mutex>
#include <thread>

#include "harness/common/Error.h"
#include "harness/results/ResultStore.h"
#include "harness/run/JobRunner.h"
#include "harness/run/ProgressBar.h"

namespace rgbdbench::harness {

RunSummary RunExperiment(const ExperimentConfig& config, const PluginRegistry& plugins,
                         const RunOptions& options, std::ostream& log) {
    PlanOptions plan_options;
    plan_options.dataset_overrides = options.dataset_overrides;
    plan_options.output = options.output;
    plan_options.shard = options.shard;
    plan_options.force = options.force;
    const std::unique_ptr<ExperimentPlan> plan = PlanExperiment(config, plugins, plan_options, log);
    const ResultStore store(plan->output);
    // Every shard writes the same manifest (same config and data): the last rename wins, and
    // all are identical.
    store.WriteManifest(plan->manifest);

    RunSummary summary;
    summary.output = store.Root();
    summary.jobs_total = static_cast<int>(plan->jobs.size());
    std::vector<const PlannedJob*> pending;
    std::int64_t pending_frames = 0;
    for (const PlannedJob& planned : plan->jobs) {
        if (!planned.stored_problem.empty())
            log << "warning: recomputing " << planned.stored_problem << "\n";
        if (planned.done) {
            ++summary.jobs_skipped;
            continue;
        }
        pending.push_back(&planned);
        pending_frames += planned.job.sequence->FrameCount();
    }
    log << config.name << ": " << summary.jobs_total << " jobs";
    if (options.shard)
        log << " in shard " << options.shard->index << "/" << options.shard->count << " (of "
            << plan->total_jobs << ")";
    log << " (" << plan->variants.size() << " tracker variants), " << summary.jobs_skipped
        << " already done, " << pending.size() << " to run -> " << store.Root().string() << "\n";
    if (pending.empty()) return summary;

    const int workers = std::max(
        1, std::min(options.jobs ? *options.jobs : config.jobs, static_cast<int>(pending.size())));
    ProgressBar progress(log, static_cast<int>(pending.size()), pending_frames,
                         options.interactive_progress);
    std::atomic<size_t> next{0};
    std::mutex summary_mutex;
    auto work = [&] {
        for (size_t i = next++; i < pending.size(); i = next++) {
            const Job& job = pending[i]->job;
            const std::string label =
                job.variant->name + " on " + job.dataset + "/" + job.sequence->name;
            JobResult result;
            bool stored = false;
            if (options.isolation) {
                IsolatedJobOutcome outcome = RunJobIsolated(
                    job, pending[i]->position, *options.isolation, store,
                    [&] { progress.FrameDone(); },
                    [&](const std::string& line) { progress.Message(label + ": " + line); });
                result = std::move(outcome.result);
                stored = outcome.stored_by_child;
            } else {
                result = RunJob(job, config.read_ahead_frames, [&] { progress.FrameDone(); });
            }
            try {
                if (!stored) store.WriteJob(job.result_path, result);
            } catch (const Error& e) {
                result.ok = false;
                result.error = e.what();
            }
            const double update_time = result.UpdateTimeSeconds();
            progress.JobDone(label, result.ok,
                             update_time > 0 ? (result.FrameCount() - 1) / update_time : 0.0);
            std::lock_guard<std::mutex> lock(summary_mutex);
            ++summary.jobs_run;
            if (!result.ok) {
                ++summary.jobs_failed;
                summary.failures.push_back(label + ": " + result.error);
            }
        }
    };
    std::vector<std::thread> threads;
    for (int w = 1; w < workers; ++w) threads.emplace_back(work);
    work();
    for (auto& thread : threads) thread.join();
    progress.Finish();
    return summary;
}

}  // namespace rgbdbench::harness
