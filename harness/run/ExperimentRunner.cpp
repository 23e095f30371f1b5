#include "harness/run/ExperimentRunner.h"

#include <atomic>
#include <mutex>
#include <set>
#include <thread>

#include "harness/common/Error.h"
#include "harness/dataset/Dataset.h"
#include "harness/results/JobKey.h"
#include "harness/results/ResultStore.h"
#include "harness/run/Job.h"
#include "harness/run/JobRunner.h"
#include "harness/run/ProgressBar.h"
#include "harness/run/Variant.h"

namespace rgbdbench::harness {

namespace fs = std::filesystem;

std::vector<DatasetConfig> EffectiveDatasets(const ExperimentConfig& config,
                                             const RunOptions& options) {
    if (options.dataset_overrides.empty()) return config.datasets;
    std::vector<DatasetConfig> datasets;
    for (size_t i = 0; i < options.dataset_overrides.size(); ++i) {
        DatasetConfig dataset;
        dataset.options.path = fs::absolute(options.dataset_overrides[i]).lexically_normal();
        dataset.name = dataset.options.path.filename().string();
        dataset.where = "--dataset " + options.dataset_overrides[i].string();
        datasets.push_back(std::move(dataset));
    }
    return datasets;
}

namespace {

struct LoadedDataset {
    std::string name;
    std::vector<Sequence> sequences;
};

std::vector<LoadedDataset> LoadDatasets(const std::vector<DatasetConfig>& configs,
                                        std::ostream& log) {
    std::vector<LoadedDataset> datasets;
    std::set<std::string> names;
    for (const DatasetConfig& config : configs) {
        PrepareSynthesizedDataset(config, log);
        CheckDatasetFolders(config);
        if (!names.insert(config.name).second)
            throw Error(config.where + ": a second dataset named '" + config.name +
                        "' (set \"name\" to tell them apart)");
        datasets.push_back({config.name, LoadDataset(config.options)});
    }
    return datasets;
}

RunManifest MakeManifest(const ExperimentConfig& config, const std::vector<Variant>& variants,
                         const std::vector<LoadedDataset>& datasets) {
    RunManifest manifest;
    manifest.experiment = config.name;
    manifest.description = config.description;
    manifest.config_file = config.source.string();
    manifest.profiles = config.profiles;
    for (const Variant& v : variants)
        manifest.variants.push_back(
            {v.name, v.id, v.plugin->Name(), v.plugin->Version(), v.tracker_type, v.parameters});
    for (const LoadedDataset& dataset : datasets)
        for (const Sequence& s : dataset.sequences)
            manifest.sequences.push_back({dataset.name, s.name, SequenceFingerprint(s),
                                          s.FrameCount(), s.ground_truth,
                                          s.ground_truth_file.string(), s.ground_truth_note,
                                          s.categories});
    return manifest;
}

}  // namespace

RunSummary RunExperiment(const ExperimentConfig& config, const PluginRegistry& plugins,
                         const RunOptions& options, std::ostream& log) {
    const std::vector<Variant> variants = ExpandVariants(config, plugins);
    const std::vector<LoadedDataset> datasets = LoadDatasets(EffectiveDatasets(config, options), log);
    const ResultStore store(options.output ? *options.output : config.output);
    store.WriteManifest(MakeManifest(config, variants, datasets));

    RunSummary summary;
    summary.output = store.Root();
    std::vector<Job> pending;
    std::int64_t pending_frames = 0;
    for (const Variant& variant : variants) {
        for (const LoadedDataset& dataset : datasets) {
            for (const Sequence& sequence : dataset.sequences) {
                Job job;
                job.variant = &variant;
                job.sequence = &sequence;
                job.experiment = config.name;
                job.dataset = dataset.name;
                job.sequence_fingerprint = SequenceFingerprint(sequence);
                job.key = ComputeJobKey(variant.plugin->BinaryHash(), variant.tracker_type,
                                        variant.parameters, job.sequence_fingerprint);
                job.result_path = store.JobPath(variant.id, dataset.name, sequence.name);
                ++summary.jobs_total;
                if (!options.force) {
                    std::string problem;
                    const auto stored = store.ReadJob(job.result_path, &problem);
                    if (!problem.empty()) log << "warning: recomputing " << problem << "\n";
                    if (stored && stored->ok && stored->job_key == job.key) {
                        ++summary.jobs_skipped;
                        continue;
                    }
                }
                pending_frames += sequence.FrameCount();
                pending.push_back(std::move(job));
            }
        }
    }
    log << config.name << ": " << summary.jobs_total << " jobs (" << variants.size()
        << " tracker variants), " << summary.jobs_skipped << " already done, " << pending.size()
        << " to run -> " << store.Root().string() << "\n";
    if (pending.empty()) return summary;

    const int workers =
        std::max(1, std::min(options.jobs ? *options.jobs : config.jobs, static_cast<int>(pending.size())));
    ProgressBar progress(log, static_cast<int>(pending.size()), pending_frames,
                         options.interactive_progress);
    std::atomic<size_t> next{0};
    std::mutex summary_mutex;
    auto work = [&] {
        for (size_t i = next++; i < pending.size(); i = next++) {
            const Job& job = pending[i];
            JobResult result = RunJob(job, config.read_ahead_frames, [&] { progress.FrameDone(); });
            const std::string label =
                job.variant->name + " on " + job.dataset + "/" + job.sequence->name;
            try {
                store.WriteJob(job.result_path, result);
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
