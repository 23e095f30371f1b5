#include <iostream>
#include <memory>

#include "harness/cli/Commands.h"
#include "harness/cli/ReportWriter.h"
#include "harness/cli/Summary.h"
#include "harness/common/Error.h"
#include "harness/eval/EvaluateRun.h"

namespace rgbdbench::cli {

namespace {

struct EvalOptions {
    std::filesystem::path results;
    std::filesystem::path ground_truth;
    std::vector<std::string> profiles;
    std::string result_format;
    std::string gt_format = "xywh";
    std::string gt_note;
    std::string vot_experiment;
    std::vector<std::string> published;
    bool json = false;
};

}  // namespace

Action AddEvalCommand(CLI::App& app) {
    auto o = std::make_shared<EvalOptions>();
    app.add_option("--results", o->results,
                   "A run folder (from `rgbdbench run`), or with --gt a folder with one subfolder "
                   "of result files per tracker")
        ->required();
    app.add_option("--gt", o->ground_truth,
                   "Ground truth: a folder of GT_<seq>.txt / <seq>.txt files (x,y,w,h) or a "
                   "dataset folder");
    app.add_option("--profile", o->profiles,
                   "Metric profile(s): ptb, stc, stc_per_sequence, otb, vot_lt, vot_lt_toolkit "
                   "(default: the run's own profiles; required with --gt)");
    CLI::Option* result_format =
        app.add_option("--result-format", o->result_format,
                       "Box format of tracker files with --gt: xywh or x1y1x2y2 (default: x1y1x2y2 "
                       "for the ptb profile, else xywh)")
            ->check(CLI::IsMember({"xywh", "x1y1x2y2"}));
    CLI::Option* gt_format =
        app.add_option("--gt-format", o->gt_format,
                       "Box format of the --gt files: xywh (default) or x1y1x2y2 (e.g. a reference "
                       "tracker's PTB-format output used as ground truth)")
            ->check(CLI::IsMember({"xywh", "x1y1x2y2"}));
    CLI::Option* gt_note = app.add_option(
        "--gt-note", o->gt_note,
        "Say under every table what the --gt boxes are when they are not annotations "
        "(e.g. \"DAL's published boxes\")");
    app.add_option("--vot-experiment", o->vot_experiment,
                   "VOT result folders with --gt: the experiment folder to read when a tracker "
                   "has several (e.g. longterm, rgbd-unsupervised, baseline)");
    app.add_option("--published", o->published,
                   "Published numbers to show beside ours, FILE#TABLE (e.g. "
                   "configs/published/otr_cvpr2019.json#stc_table2); repeatable");
    app.add_flag("--json", o->json, "Print the numbers as JSON instead of tables");
    return [o, result_format, gt_format, gt_note] {
        harness::ExperimentEvaluation evaluation;
        if (o->ground_truth.empty()) {
            // A run folder is scored against the ground truth it recorded, in our own format:
            // these options would change nothing, and ignoring them silently misleads.
            for (const CLI::Option* option : {result_format, gt_format, gt_note})
                if (option->count() > 0)
                    throw harness::Error(
                        option->get_name() +
                        " applies to result folders scored with --gt only; a "
                        "run folder is scored against the ground truth it recorded");
            evaluation = harness::EvaluateRunFolder(o->results, o->profiles);
        } else {
            if (o->profiles.empty())
                throw harness::Error("--profile is required with --gt (e.g. --profile stc)");
            harness::ResultFolderOptions options;
            options.ground_truth = o->ground_truth;
            options.results = o->results;
            options.profiles = o->profiles;
            options.ground_truth_format =
                o->gt_format == "xywh" ? harness::BoxFormat::kXYWH : harness::BoxFormat::kX1Y1X2Y2;
            options.ground_truth_note = o->gt_note;
            options.vot_experiment = o->vot_experiment;
            if (!o->result_format.empty())
                options.result_format = o->result_format == "xywh" ? harness::BoxFormat::kXYWH
                                                                   : harness::BoxFormat::kX1Y1X2Y2;
            evaluation = harness::EvaluateResultFolders(options);
        }
        AddPublishedTables(evaluation, o->published);
        if (o->json) PrintJson(evaluation, std::cout);
        else PrintTables(evaluation, std::cout);
        return 0;
    };
}

}  // namespace rgbdbench::cli
