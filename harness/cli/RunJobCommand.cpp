// `rgbdbench run-job`: the hidden child mode of `run --isolate` (harness/run/IsolatedJob.h).
// It plans the same config as the parent did (same --dataset, --out, --plugin-dir), takes the
// job at the parent's position, checks that its key is the one the parent planned, runs it and
// stores its result through the same ResultStore code path as an in-process run.
#include <signal.h>
#include <sys/prctl.h>
#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <memory>
#include <opencv2/core/utility.hpp>

#include "harness/cli/Commands.h"
#include "harness/common/Error.h"
#include "harness/config/ExperimentConfig.h"
#include "harness/results/ResultStore.h"
#include "harness/run/ExperimentPlan.h"
#include "harness/run/IsolatedJob.h"
#include "harness/run/JobRunner.h"

namespace rgbdbench::cli {

namespace {

// The job's process leads its own process group (IsolatedJob.cpp): when the run dies, this
// ends the whole group, i.e. the job and whatever its tracker started. Async-signal-safe.
void EndOwnProcessGroup(int) { kill(0, SIGKILL); }

struct RunJobOptions {
    std::filesystem::path config;
    std::vector<std::filesystem::path> datasets;
    std::filesystem::path out;
    int opencv_threads = -1;
    int position = -1;
    std::string key;
    int parent = 0;
};

}  // namespace

Action AddRunJobCommand(CLI::App& app, const PluginOptions& plugins) {
    auto o = std::make_shared<RunJobOptions>();
    app.add_option("config", o->config, "Experiment config (JSON)")->required();
    app.add_option("--dataset", o->datasets, "As `run --dataset`");
    app.add_option("--out", o->out, "As `run --out`");
    app.add_option("--opencv-threads", o->opencv_threads, "As `run --opencv-threads`")
        ->check(CLI::Range(1, kMaxOpenCvThreads));
    app.add_option("--position", o->position, "The job's position in the full job list")->required();
    app.add_option("--key", o->key, "The job key the parent planned")->required();
    app.add_option("--parent", o->parent, "The parent's pid: die with it");
    return [o, &plugins] {
        if (o->parent > 0) {
            // Die with the parent (Ctrl-C, SIGTERM or kill -9 of `run` leaves no orphans), and
            // take the processes the tracker started along; if the parent is gone already,
            // before prctl took effect, stop now.
            if (getpgrp() == getpid()) {
                struct sigaction action {};
                action.sa_handler = EndOwnProcessGroup;
                sigemptyset(&action.sa_mask);
                sigaction(SIGTERM, &action, nullptr);
                prctl(PR_SET_PDEATHSIG, SIGTERM);
            } else {
                prctl(PR_SET_PDEATHSIG, SIGKILL);
            }
            if (getppid() != o->parent) return 1;
        }
        const harness::ChildProgress progress;
        const harness::ExperimentConfig config = harness::ReadExperimentConfig(o->config);
        if (o->opencv_threads > 0) cv::setNumThreads(o->opencv_threads);
        const harness::PluginRegistry registry(PluginFolders(plugins));
        harness::PlanOptions plan_options;
        plan_options.dataset_overrides = o->datasets;
        if (!o->out.empty()) plan_options.output = o->out;
        plan_options.force = true;  // the parent decided that this job runs: no stored results read
        plan_options.only_position = o->position;
        const std::unique_ptr<harness::ExperimentPlan> plan =
            harness::PlanExperiment(config, registry, plan_options, std::cerr);
        const harness::PlannedJob* planned = nullptr;
        for (const auto& candidate : plan->jobs)
            if (candidate.position == o->position) planned = &candidate;
        if (!planned)
            throw harness::Error("no job at position " + std::to_string(o->position) +
                                 ": the config plans " + std::to_string(plan->total_jobs) +
                                 " jobs");
        const harness::Job& job = planned->job;
        if (job.key != o->key)
            throw harness::Error("job " + std::to_string(o->position) + " (" + job.variant->name +
                                 " on " + job.dataset + "/" + job.sequence->name +
                                 ") is not the job the run "
                                 "planned (key " +
                                 job.key + ", planned " + o->key +
                                 "): the config, a plugin or the data changed during the run");
        progress.Ready();
        int frame = 0;
        const harness::JobResult result =
            harness::RunJob(job, config.read_ahead_frames, [&] { progress.FrameDone(frame++); });
        harness::ResultStore(plan->output).WriteJob(job.result_path, result);
        progress.Stored();
        // The result is stored and nothing is left to do: skip the plugins' static destructors
        // and unloading, so that a plugin crashing at exit cannot fail a job it finished.
        std::cout.flush();
        std::cerr.flush();
        std::fflush(nullptr);
        _exit(0);
        return 0;
    };
}

}  // namespace rgbdbench::cli
