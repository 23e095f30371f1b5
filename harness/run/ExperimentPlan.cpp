#include "harness/run/ExperimentPlan.h"

#include <cstdio>
#include <map>
#include <set>

#include "harness/common/Error.h"
#include "harness/dataset/Dataset.h"
#include "harness/results/JobKey.h"
#include "harness/results/ResultStore.h"
#include "harness/run/SynthesizedDataset.h"

namespace rgbdbench::harness {

namespace fs = std::filesystem;

Shard ParseShard(const std::string& text) {
    int index = -1, count = 0;
    char tail = 0;
    if (std::sscanf(text.c_str(), "%d/%d%c", &index, &count, &tail) != 2 || count < 1 ||
        index < 0 || index >= count)
        throw Error("--shard: expected K/N with 0 <= K < N (e.g. 0/4), found '" + text + "'");
    return {index, count};
}

int ExperimentPlan::DoneCount() const {
    int done = 0;
    for (const auto& job : jobs) done += job.done ? 1 : 0;
    return done;
}

std::vector<DatasetConfig> EffectiveDatasets(const ExperimentConfig& config,
                                             const std::vector<fs::path>& overrides) {
    if (overrides.empty()) return config.datasets;
    std::vector<DatasetConfig> datasets;
    for (const fs::path& path : overrides) {
        DatasetConfig dataset;
        dataset.options.path = fs::absolute(path).lexically_normal();
        dataset.name = DefaultDatasetName(dataset.options.path);
        dataset.where = "--dataset " + path.string();
        datasets.push_back(std::move(dataset));
    }
    return datasets;
}

namespace {

// warn: say which subfolders were skipped (not in an isolated job's own process, which plans
// what its parent has planned and said already).
std::vector<LoadedDataset> LoadDatasets(const std::vector<DatasetConfig>& configs,
                                        std::ostream& log, bool warn) {
    std::vector<LoadedDataset> datasets;
    std::set<std::string> names;
    for (const DatasetConfig& config : configs) {
        PrepareSynthesizedDataset(config, log);
        CheckDatasetFolders(config);
        if (!names.insert(config.name).second)
            throw Error(config.where + ": a second dataset named '" + config.name +
                        "' (set \"name\" to tell them apart)");
        std::vector<SkippedFolder> skipped;
        datasets.push_back({config.name, LoadDataset(config.options, &skipped)});
        if (warn && !skipped.empty())
            log << "warning: " << DescribeSkippedFolders(config.where, skipped) << "\n";
    }
    return datasets;
}

// Results inside a dataset folder would sit among its sequences (a loader sees a folder that is
// no sequence; re-rendering a synthesized suite refuses to delete them): refused.
void RefuseOutputInsideDatasets(const fs::path& output,
                                const std::vector<DatasetConfig>& datasets) {
    std::error_code ec;
    const fs::path out = fs::weakly_canonical(fs::absolute(output), ec);
    if (ec) return;
    for (const DatasetConfig& dataset : datasets) {
        const fs::path data = fs::weakly_canonical(fs::absolute(dataset.options.path), ec);
        if (ec) continue;
        const fs::path relative = out.lexically_relative(data);  // "." when the same folder
        if (relative.empty() || *relative.begin() == "..") continue;
        throw Error(output.string() + ": the output folder is inside the dataset folder " +
                    dataset.options.path.string() + " (" + dataset.where +
                    "): results must not be written among the data; give another --out or "
                    "\"output\"");
    }
}

RunManifest MakeManifest(const ExperimentConfig& config, const std::vector<Variant>& variants,
                         const std::vector<LoadedDataset>& datasets) {
    RunManifest manifest;
    manifest.experiment = config.name;
    manifest.description = config.description;
    manifest.config_file = config.source.string();
    manifest.profiles = config.profiles;
    manifest.published = config.published;
    for (const Variant& v : variants)
        manifest.variants.push_back(
            {v.name, v.id, v.plugin->Name(), v.plugin->Version(), v.tracker_type, v.parameters});
    for (const LoadedDataset& dataset : datasets)
        for (const Sequence& s : dataset.sequences)
            manifest.sequences.push_back(
                {dataset.name, s.name, SequenceFingerprint(s), s.FrameCount(), s.ground_truth,
                 s.ground_truth_file.string(), s.ground_truth_note, s.categories, s.image_size});
    return manifest;
}

}  // namespace

std::unique_ptr<ExperimentPlan> PlanExperiment(const ExperimentConfig& config,
                                               const PluginRegistry& plugins,
                                               const PlanOptions& options, std::ostream& log) {
    auto plan = std::make_unique<ExperimentPlan>();
    plan->output = options.output ? *options.output : config.output;
    plan->variants = ExpandVariants(config, plugins);
    const std::vector<DatasetConfig> datasets =
        EffectiveDatasets(config, options.dataset_overrides);
    RefuseOutputInsideDatasets(plan->output, datasets);
    plan->datasets = LoadDatasets(datasets, log, !options.only_position);
    const ResultStore store(plan->output);
    const Shard shard = options.shard.value_or(Shard{});
    // One fingerprint per sequence (it stats every frame file), shared by all variants; the
    // manifest lists the sequences in this same dataset-then-sequence order. A plan of one job
    // fingerprints that job's sequence only (below).
    std::map<const Sequence*, std::string> fingerprints;
    if (!options.only_position) {
        plan->manifest = MakeManifest(config, plan->variants, plan->datasets);
        for (size_t d = 0, m = 0; d < plan->datasets.size(); ++d)
            for (const Sequence& sequence : plan->datasets[d].sequences)
                fingerprints[&sequence] = plan->manifest.sequences[m++].fingerprint;
    }
    int position = 0;
    for (const Variant& variant : plan->variants) {
        for (const LoadedDataset& dataset : plan->datasets) {
            for (const Sequence& sequence : dataset.sequences) {
                const int here = position++;
                if (here % shard.count != shard.index) continue;
                if (options.only_position && here != *options.only_position) continue;
                if (!fingerprints.count(&sequence))
                    fingerprints[&sequence] = SequenceFingerprint(sequence);
                PlannedJob planned;
                planned.position = here;
                Job& job = planned.job;
                job.variant = &variant;
                job.sequence = &sequence;
                job.experiment = config.name;
                job.dataset = dataset.name;
                job.sequence_fingerprint = fingerprints.at(&sequence);
                job.parameters = JobParameters(variant, dataset.name, sequence.name);
                job.key = ComputeJobKey(variant.plugin->BinaryHash(), variant.tracker_type,
                                        job.parameters, job.sequence_fingerprint);
                job.result_path = store.JobPath(variant.id, dataset.name, sequence.name);
                if (!options.force) {
                    const auto stored = store.ReadJob(job.result_path, &planned.stored_problem);
                    planned.done = stored && stored->ok && stored->job_key == job.key;
                }
                plan->jobs.push_back(std::move(planned));
            }
        }
    }
    plan->total_jobs = position;
    return plan;
}

void PrintPlan(const ExperimentPlan& plan, std::ostream& out) {
    for (const PlannedJob& planned : plan.jobs) {
        const Job& job = planned.job;
        char line[64];
        std::snprintf(line, sizeof line, "%5d  %-7s ", planned.position,
                      planned.done ? "done" : "pending");
        out << line << job.variant->name << "  " << job.dataset << "/" << job.sequence->name << "  "
            << job.sequence->FrameCount() << " frames\n";
    }
    long frames = 0;
    for (const PlannedJob& planned : plan.jobs)
        if (!planned.done) frames += planned.job.sequence->FrameCount();
    out << plan.jobs.size() << " of " << plan.total_jobs << " jobs in this slice ("
        << plan.variants.size() << " tracker variants), " << plan.DoneCount() << " done, "
        << plan.jobs.size() - static_cast<size_t>(plan.DoneCount()) << " pending (" << frames
        << " frames) -> " << plan.output.string() << "\n";
}

nlohmann::json PlanToJson(const ExperimentPlan& plan) {
    nlohmann::json jobs = nlohmann::json::array();
    for (const PlannedJob& planned : plan.jobs)
        jobs.push_back({{"position", planned.position},
                        {"variant", planned.job.variant->name},
                        {"dataset", planned.job.dataset},
                        {"sequence", planned.job.sequence->name},
                        {"frames", planned.job.sequence->FrameCount()},
                        {"key", planned.job.key},
                        {"done", planned.done}});
    return {{"output", plan.output.string()},
            {"total_jobs", plan.total_jobs},
            {"slice_jobs", plan.jobs.size()},
            {"done", plan.DoneCount()},
            {"jobs", jobs}};
}

}  // namespace rgbdbench::harness
