#include "harness/eval/EvaluateRun.h"

#include <algorithm>
#include <fstream>
#include <map>
#include <set>

#include "harness/common/Error.h"
#include "harness/common/JsonFile.h"
#include "harness/dataset/Dataset.h"
#include "harness/eval/BoxFormatHint.h"
#include "harness/eval/VotResults.h"
#include "harness/results/ResultStore.h"
#include "metrics/Evaluation.h"

namespace rgbdbench::harness {

namespace fs = std::filesystem;

std::vector<std::string> OrderCategories(const std::vector<std::vector<std::string>>& per_sequence) {
    static const std::vector<std::string> kPtbOrder = {
        "human", "animal",    "rigid",        "large",   "small", "slow",
        "fast",  "occlusion", "no_occlusion", "passive", "active"};
    std::set<std::string> all;
    for (const auto& list : per_sequence) all.insert(list.begin(), list.end());
    std::vector<std::string> ordered;
    for (const auto& name : kPtbOrder)
        if (all.erase(name)) ordered.push_back(name);
    ordered.insert(ordered.end(), all.begin(), all.end());
    return ordered;
}

namespace {

std::vector<metrics::MetricProfile> ResolveProfiles(const std::vector<std::string>& names) {
    std::vector<metrics::MetricProfile> profiles;
    for (const auto& name : names) {
        try {
            profiles.push_back(metrics::GetMetricProfile(name));
        } catch (const std::exception& e) {
            throw Error(std::string("--profile: ") + e.what());
        }
    }
    return profiles;
}

// The sequences of `tracked` that belong to `dataset` (dataset_of[i] is tracked[i]'s).
std::vector<metrics::TrackedSequence> OfDataset(const std::vector<metrics::TrackedSequence>& tracked,
                                                const std::vector<std::string>& dataset_of,
                                                const std::string& dataset) {
    std::vector<metrics::TrackedSequence> subset;
    for (size_t i = 0; i < tracked.size(); ++i)
        if (dataset_of[i] == dataset) subset.push_back(tracked[i]);
    return subset;
}

// Scores the same tracked sequences under every profile. With `dataset_of` (for each variant,
// the dataset of each tracked sequence) and two or more evaluation.datasets, each dataset is
// scored alone too.
void ScoreUnderProfiles(ExperimentEvaluation& evaluation,
                        const std::vector<metrics::MetricProfile>& profiles,
                        const std::vector<VariantEvaluation>& variants,
                        const std::vector<std::vector<metrics::TrackedSequence>>& tracked,
                        const std::vector<std::vector<std::string>>* dataset_of = nullptr) {
    const bool per_dataset = dataset_of != nullptr && evaluation.datasets.size() > 1;
    for (const auto& profile : profiles) {
        ProfileEvaluation scored;
        scored.profile = profile;
        for (size_t v = 0; v < variants.size(); ++v) {
            VariantEvaluation variant = variants[v];
            if (!tracked[v].empty())
                variant.evaluation = metrics::EvaluateTracker(profile, tracked[v]);
            if (per_dataset) {
                for (const std::string& dataset : evaluation.datasets) {
                    const auto subset = OfDataset(tracked[v], (*dataset_of)[v], dataset);
                    if (!subset.empty())
                        variant.per_dataset[dataset] =
                            metrics::EvaluateTracker(profile, subset).overall;
                }
            }
            scored.variants.push_back(std::move(variant));
        }
        evaluation.profiles.push_back(std::move(scored));
    }
}

std::string Plural(size_t n, const char* word) {
    return std::to_string(n) + " " + word + (n == 1 ? "" : "s");
}

}  // namespace

ExperimentEvaluation EvaluateRunFolder(const fs::path& run_folder,
                                       const std::vector<std::string>& profile_names) {
    const ResultStore store(run_folder);
    const RunManifest manifest = store.ReadManifest();
    const auto profiles =
        ResolveProfiles(profile_names.empty() ? manifest.profiles : profile_names);

    ExperimentEvaluation evaluation;
    evaluation.name = manifest.experiment;
    std::vector<const ManifestSequence*> scored;
    std::vector<std::string> without_gt, notes;
    int frames = 0;
    for (const auto& s : manifest.sequences) {
        if (s.ground_truth.empty()) {
            without_gt.push_back(s.dataset + "/" + s.name);
            continue;
        }
        scored.push_back(&s);
        if (std::find(evaluation.datasets.begin(), evaluation.datasets.end(), s.dataset) ==
            evaluation.datasets.end())
            evaluation.datasets.push_back(s.dataset);
        frames += s.frames;
        if (!s.ground_truth_note.empty() &&
            std::find(notes.begin(), notes.end(), s.ground_truth_note) == notes.end())
            notes.push_back(s.ground_truth_note);
    }
    if (scored.empty())
        throw Error(run_folder.string() +
                    ": no sequence of this run has ground truth, so nothing can be scored (PTB "
                    "evaluation-set ground truth is on the PTB server: submit the ptb_submission "
                    "folder of `rgbdbench report`; or give a reference with the dataset's "
                    "\"ground_truth\" key)");
    std::string description;
    for (const auto& d : std::set<std::string>(evaluation.datasets.begin(),
                                               evaluation.datasets.end()))  // sorted, as before
        description += (description.empty() ? "" : ", ") + d;
    evaluation.dataset_description = description + " (" + Plural(scored.size(), "sequence") + ", " +
                                     Plural(frames, "frame") + ")";
    for (const auto& note : notes)
        evaluation.ground_truth_note += (evaluation.ground_truth_note.empty() ? "" : "; ") + note;
    if (!without_gt.empty()) {
        std::string list;
        for (const auto& s : without_gt) list += (list.empty() ? "" : ", ") + s;
        evaluation.notes.push_back("not scored (no ground truth): " + list);
    }
    std::vector<std::vector<std::string>> categories;
    for (const auto* s : scored) categories.push_back(s->categories);
    evaluation.categories = OrderCategories(categories);

    std::vector<VariantEvaluation> variants;
    std::vector<std::vector<metrics::TrackedSequence>> tracked(manifest.variants.size());
    std::vector<std::vector<std::string>> dataset_of(manifest.variants.size());
    for (size_t v = 0; v < manifest.variants.size(); ++v) {
        const ManifestVariant& mv = manifest.variants[v];
        VariantEvaluation variant;
        variant.variant = mv.name;
        variant.plugin = mv.plugin;
        variant.tracker_type = mv.tracker_type;
        double update_time = 0, init_time = 0;
        long update_frames = 0;
        for (const auto* s : scored) {
            std::string problem;
            const auto job = store.ReadSlot(manifest, mv, *s, &problem);
            if (!job || !job->ok || job->FrameCount() != s->frames) {
                ++variant.jobs_failed;
                variant.failed_sequences.push_back(SequenceLabel(*s, manifest));
                if (evaluation.datasets.size() > 1) ++variant.failed_per_dataset[s->dataset];
                variant.failure_reasons.push_back(
                    !problem.empty() ? problem
                    : !job           ? std::string("not run")
                    : !job->ok       ? job->error
                                     : "stored result has " + std::to_string(job->FrameCount()) +
                                     " frames, the sequence " + std::to_string(s->frames));
                continue;
            }
            ++variant.jobs_done;
            update_time += job->UpdateTimeSeconds();
            init_time += job->InitTimeSeconds();
            update_frames += job->FrameCount() - 1;
            tracked[v].push_back({SequenceLabel(*s, manifest), s->ground_truth, job->boxes,
                                  job->confidence, s->categories, s->image_size});
            dataset_of[v].push_back(s->dataset);
        }
        variant.fps = update_time > 0 ? update_frames / update_time : 0;
        variant.init_time_s = variant.jobs_done > 0 ? init_time / variant.jobs_done : 0;
        variants.push_back(std::move(variant));
    }
    ScoreUnderProfiles(evaluation, profiles, variants, tracked, &dataset_of);
    return evaluation;
}

namespace {

struct GroundTruthSequence {
    std::string name;
    std::vector<metrics::MaybeBox> boxes;
    std::vector<std::string> categories;
    metrics::ImageSize image_size;  // unknown for a folder of box files
};

// A folder of GT_<seq>.txt / <seq>.txt files, or any dataset folder LoadDataset reads (its
// subfolders that are no sequence are described in *skipped_note).
std::vector<GroundTruthSequence> ReadGroundTruth(const fs::path& folder, BoxFormat format,
                                                 std::string* skipped_note) {
    if (!fs::is_directory(folder))
        throw Error(folder.string() + ": ground-truth folder does not exist");
    std::vector<GroundTruthSequence> sequences;
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(folder))
        if (entry.is_regular_file() && entry.path().extension() == ".txt")
            files.push_back(entry.path());
    // A VOT dataset's root holds list.txt: it is a dataset folder, not a folder of box files.
    if (!files.empty() && !fs::is_regular_file(folder / "list.txt")) {
        std::sort(files.begin(), files.end());
        for (const auto& file : files) {
            std::string name = file.stem().string();
            if (name.rfind("GT_", 0) == 0) name = name.substr(3);
            BoxFileOptions options;
            options.format = format;
            sequences.push_back({name, ReadBoxFile(file, options), {}, {}});
        }
        return sequences;
    }
    DatasetOptions options;
    options.path = folder;
    std::vector<SkippedFolder> skipped;
    const std::vector<Sequence> loaded = LoadDataset(options, &skipped);
    if (!skipped.empty())
        *skipped_note = DescribeSkippedFolders("ground truth " + folder.string(), skipped);
    for (const Sequence& s : loaded) {
        if (!s.HasGroundTruth()) throw Error(s.root.string() + ": sequence has no ground truth");
        sequences.push_back({s.name, s.ground_truth, s.categories, s.image_size});
    }
    return sequences;
}

// One tracker's result on one sequence: our .json, a box file, or a VOT trajectory. `truth` is
// the sequence's ground truth (a VOT trajectory's initialisation frame takes its first box);
// `repetitions` is set to the number of VOT repetitions found (1 for other formats).
// format_note says how the box files are read and how to read them otherwise, for messages.
// *from_box_file: the boxes came from a text file (not our .json or VOT's), in `format`.
std::vector<metrics::MaybeBox> ReadTrackerFile(
    const fs::path& tracker_folder, const std::string& tracker, const GroundTruthSequence& truth,
    BoxFormat format, const std::string& format_note, const std::string& vot_experiment,
    std::vector<double>* confidence, int* repetitions, bool* from_box_file) {
    const std::string& sequence = truth.name;
    *repetitions = 1;
    *from_box_file = false;
    const std::vector<fs::path> candidates = {tracker_folder / (sequence + ".json"),
                                              tracker_folder / (tracker + "_" + sequence + ".txt"),
                                              tracker_folder / (sequence + ".txt")};
    std::vector<fs::path> found;
    for (const fs::path& candidate : candidates)
        if (fs::is_regular_file(candidate)) found.push_back(candidate);
    if (found.size() > 1) {
        std::string names;
        for (const fs::path& file : found)
            names += (names.empty() ? "" : " and ") + file.filename().string();
        throw Error(tracker_folder.string() + ": holds " + names + " for sequence '" + sequence +
                    "'; which one is the result is not clear: keep one");
    }
    if (found.empty()) {
        if (const auto vot = FindVotTrajectory(tracker_folder, sequence, vot_experiment)) {
            if (truth.boxes.empty() || !truth.boxes.front())
                throw Error(vot->string() +
                            ": a VOT trajectory starts at the initialisation, but the "
                            "ground truth of '" +
                            sequence + "' has no first box");
            VotTrajectory trajectory = ReadVotTrajectory(*vot, *truth.boxes.front());
            *confidence = std::move(trajectory.confidence);
            *repetitions = trajectory.repetitions;
            return std::move(trajectory.boxes);
        }
        throw Error(tracker_folder.string() + ": no result for sequence '" + sequence +
                    "' (looked for " + tracker + "_" + sequence + ".txt, " + sequence + ".txt, " +
                    sequence + ".json, " + "and VOT's [<experiment>/]" + sequence + "/" + sequence +
                    "_001.{txt,bin})");
    }
    const fs::path& file = found.front();
    if (file.extension() == ".json") {
        JobResult job = JobResultFromJson(ReadJsonFile(file, "job result"), file.string());
        if (!job.ok) throw Error(file.string() + ": the job failed: " + job.error);
        *confidence = job.confidence;
        return job.boxes;
    }
    *from_box_file = true;
    BoxFileOptions options;
    options.format = format;
    try {
        return ReadBoxFile(file, options);
    } catch (const Error& e) {
        throw Error(std::string(e.what()) + " (" + format_note + ")");
    }
}

}  // namespace

ExperimentEvaluation EvaluateResultFolders(const ResultFolderOptions& options) {
    const auto profiles = ResolveProfiles(options.profiles);
    if (profiles.empty()) throw Error("--profile: give at least one metric profile");
    std::string skipped_note;
    const auto ground_truth =
        ReadGroundTruth(options.ground_truth, options.ground_truth_format, &skipped_note);
    if (!fs::is_directory(options.results))
        throw Error(options.results.string() + ": results folder does not exist");
    std::vector<fs::path> trackers;
    for (const auto& entry : fs::directory_iterator(options.results))
        if (entry.is_directory()) trackers.push_back(entry.path());
    std::sort(trackers.begin(), trackers.end());
    if (trackers.empty())
        throw Error(options.results.string() +
                    ": no tracker subfolders (expected one per tracker)");

    ExperimentEvaluation evaluation;
    evaluation.name = options.results.filename().string();
    int frames = 0;
    std::vector<std::vector<std::string>> categories;
    for (const auto& s : ground_truth) {
        frames += static_cast<int>(s.boxes.size());
        categories.push_back(s.categories);
    }
    evaluation.dataset_description = options.ground_truth.string() + " (" +
                                     Plural(ground_truth.size(), "sequence") + ", " +
                                     Plural(frames, "frame") + ")";
    evaluation.categories = OrderCategories(categories);
    evaluation.ground_truth_note = options.ground_truth_note;
    if (!skipped_note.empty()) evaluation.notes.push_back(skipped_note);

    std::set<std::string> truncated;  // tracker/sequence whose file had rows past the last frame
    std::set<std::string> repeated;   // tracker/sequence with VOT repetitions beyond the first
    // Formats may differ per profile (ptb defaults to x1,y1,x2,y2), so read per profile.
    for (const auto& profile : profiles) {
        const BoxFormat format =
            options.result_format
                ? *options.result_format
                : (profile.name == "ptb" ? BoxFormat::kX1Y1X2Y2 : BoxFormat::kXYWH);
        const std::string format_note =
            std::string("read as ") + (format == BoxFormat::kXYWH ? "x,y,w,h" : "x1,y1,x2,y2") +
            (options.result_format ? ", as --result-format says"
                                   : ", the default of profile " + profile.name) +
            "; --result-format " + (format == BoxFormat::kXYWH ? "x1y1x2y2" : "xywh") +
            " reads them the other way";
        std::vector<VariantEvaluation> variants;
        std::vector<std::vector<metrics::TrackedSequence>> tracked;
        for (const auto& folder : trackers) {
            VariantEvaluation variant;
            variant.variant = folder.filename().string();
            std::vector<metrics::TrackedSequence> sequences;
            bool all_box_files = true;
            for (const auto& s : ground_truth) {
                std::vector<double> confidence;
                int repetitions = 1;
                bool from_box_file = false;
                auto boxes = ReadTrackerFile(folder, variant.variant, s, format, format_note,
                                             options.vot_experiment, &confidence, &repetitions,
                                             &from_box_file);
                if (repetitions > 1)
                    repeated.insert(folder.filename().string() + "/" + s.name + " (" +
                                    std::to_string(repetitions) + ")");
                all_box_files = all_box_files && from_box_file;
                // Rows past the last frame are dropped (three files of the STC release carry
                // such rows after a correct first row); a result shorter than the ground truth
                // would leave frames unscored and is an error.
                if (boxes.size() > s.boxes.size()) {
                    boxes.resize(s.boxes.size());
                    if (!confidence.empty()) confidence.resize(s.boxes.size());
                    truncated.insert(folder.filename().string() + "/" + s.name);
                }
                if (boxes.size() < s.boxes.size())
                    throw Error((folder / s.name).string() + ": tracker result has " +
                                std::to_string(boxes.size()) + " frames, ground truth " +
                                std::to_string(s.boxes.size()));
                sequences.push_back({s.name, s.boxes, std::move(boxes), std::move(confidence),
                                     s.categories, s.image_size});
                ++variant.jobs_done;
            }
            if (all_box_files) {
                std::vector<ReadBoxes> read;
                for (const auto& sequence : sequences)
                    read.push_back({&sequence.ground_truth, &sequence.prediction});
                const std::string hint = BoxFormatHint(variant.variant, read, format);
                if (!hint.empty() && std::find(evaluation.notes.begin(), evaluation.notes.end(),
                                               hint) == evaluation.notes.end())
                    evaluation.notes.push_back(hint);
            }
            variants.push_back(std::move(variant));
            tracked.push_back(std::move(sequences));
        }
        ScoreUnderProfiles(evaluation, {profile}, variants, tracked);
    }
    if (!truncated.empty()) {
        std::string list;
        for (const auto& t : truncated) list += (list.empty() ? "" : ", ") + t;
        evaluation.notes.push_back(
            "result rows past the last ground-truth frame were ignored in: " + list);
    }
    if (!repeated.empty()) {
        std::string list;
        for (const auto& r : repeated) list += (list.empty() ? "" : ", ") + r;
        evaluation.notes.push_back("only the first VOT repetition (_001) is scored; repetitions "
                                   "found: " +
                                   list);
    }
    return evaluation;
}

}  // namespace rgbdbench::harness
