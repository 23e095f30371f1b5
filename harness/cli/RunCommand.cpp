#include <unistd.h>

#include <iostream>
#include <memory>
#include <opencv2/core/utility.hpp>

#include "harness/cli/Commands.h"
#include "harness/cli/ReportWriter.h"
#include "harness/common/Error.h"
#include "harness/config/ExperimentConfig.h"
#include "harness/run/ExperimentRunner.h"
#include "harness/run/IsolatedJob.h"

namespace rgbdbench::cli {

namespace {

struct RunCommandOptions {
    std::filesystem::path config;
    std::vector<std::filesystem::path> datasets;
    std::filesystem::path out;
    int jobs = 0;
    bool force = false;
    bool no_report = false;
    int opencv_threads = -1;
    std::string shard;
    bool isolate = false;
    double frame_timeout_s = 0;  // only when given; else the config's
};

// The child's command line: the same plugin folders, config, datasets, output and OpenCV
// threads, so that it plans exactly the parent's job list (RunJobCommand.cpp).
std::vector<std::string> ChildCommand(const RunCommandOptions& o, const PluginOptions& plugins) {
    std::vector<std::string> command = {"rgbdbench"};
    for (const auto& folder : plugins.folders)
        command.insert(command.end(), {"--plugin-dir", folder.string()});
    command.insert(command.end(), {"run-job", o.config.string()});
    for (const auto& dataset : o.datasets)
        command.insert(command.end(), {"--dataset", dataset.string()});
    if (!o.out.empty()) command.insert(command.end(), {"--out", o.out.string()});
    if (o.opencv_threads > 0)
        command.insert(command.end(), {"--opencv-threads", std::to_string(o.opencv_threads)});
    return command;
}

}  // namespace

Action AddRunCommand(CLI::App& app, const PluginOptions& plugins) {
    auto o = std::make_shared<RunCommandOptions>();
    app.add_option("config", o->config, "Experiment config (JSON)")->required();
    app.add_option("--dataset", o->datasets,
                   "Run on this PTB- or STC-layout folder instead of the config's datasets (a "
                   "folder of sequences or one sequence; repeatable)");
    app.add_option("--out", o->out, "Output folder (default: the config's \"output\")");
    app.add_option("-j,--jobs", o->jobs, "Parallel jobs (default: the config's \"jobs\")")
        ->check(PositiveInteger());
    app.add_flag("--force", o->force, "Recompute every job, even those already stored");
    app.add_option("--shard", o->shard,
                   "Run only slice K/N of the job list (jobs at positions j with j % N == K; "
                   "stable across re-runs): one slice per Slurm array task");
    app.add_option("--opencv-threads", o->opencv_threads,
                   "Threads of OpenCV's parallel loops inside the trackers (process-wide; 1 "
                   "measures single-core speed; at most " +
                       std::to_string(kMaxOpenCvThreads) + "; default: OpenCV's own choice)")
        ->check(CLI::Range(1, kMaxOpenCvThreads));
    CLI::Option* isolate = app.add_flag(
        "--isolate,!--no-isolate", o->isolate,
        "Run each job in its own process: a tracker that crashes, aborts or exceeds the "
        "per-frame time limit fails that job only (the reason is stored) and the run goes on "
        "(default: the config's \"isolate\", false)");
    CLI::Option* frame_timeout =
        app.add_option("--frame-timeout", o->frame_timeout_s,
                       "Isolated runs: kill a job when one frame (the first includes creating the "
                       "tracker) takes longer than this many seconds; 0: no limit (default: the "
                       "config's \"frame_timeout_s\", 300)")
            ->check(FiniteNonNegativeNumber());
    app.add_flag("--no-report", o->no_report, "Do not evaluate and write the report afterwards");
    return [o, &plugins, isolate, frame_timeout] {
        const harness::ExperimentConfig config = harness::ReadExperimentConfig(o->config);
        const bool isolated = isolate->count() > 0 ? o->isolate : config.isolate;
        if (frame_timeout->count() > 0 && !isolated)
            throw harness::Error("--frame-timeout applies to isolated runs only: add --isolate (or "
                                 "\"isolate\": true in the config)");
        // Plugins share the process's libopencv_core, so this reaches OpenCV inside them too.
        if (o->opencv_threads > 0) cv::setNumThreads(o->opencv_threads);
        const harness::PluginRegistry registry(PluginFolders(plugins));
        harness::RunOptions options;
        if (o->jobs > 0) options.jobs = o->jobs;
        options.force = o->force;
        options.dataset_overrides = o->datasets;
        if (!o->out.empty()) options.output = o->out;
        if (!o->shard.empty()) options.shard = harness::ParseShard(o->shard);
        options.interactive_progress = isatty(STDERR_FILENO) != 0;
        if (isolated) {
            options.isolation.emplace();
            options.isolation->command = ChildCommand(*o, plugins);
            options.isolation->frame_timeout_s =
                frame_timeout->count() > 0 ? o->frame_timeout_s : config.frame_timeout_s;
        }
        const harness::RunSummary summary =
            harness::RunExperiment(config, registry, options, std::cerr);
        for (const auto& failure : summary.failures) std::cerr << "failed: " << failure << "\n";
        std::cerr << summary.jobs_run << " jobs run (" << summary.jobs_failed << " failed), "
                  << summary.jobs_skipped << " skipped as already done\n";
        // A shard sees only its own jobs; the report comes from `rgbdbench report` once all are done.
        if (!o->no_report && !options.shard)
            WriteRunReport(summary.output, summary.output / "report", config.profiles,
                           config.published, true, std::cerr);
        return summary.jobs_failed == 0 ? 0 : 1;
    };
}

}  // namespace rgbdbench::cli
