// Turning stored results into numbers: a run folder written by `rgbdbench run`, or a folder of
// result files from elsewhere (one subfolder per tracker) against a ground-truth folder.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "harness/dataset/BoxFile.h"
#include "harness/eval/ExperimentEvaluation.h"

namespace rgbdbench::harness {

// Scores every variant of a run under the given profiles (empty: the run's own profiles), against
// the ground truth recorded in the run's manifest. Sequences without ground truth are left out
// and named in the ground_truth_note; if none has any, throws Error saying so.
ExperimentEvaluation EvaluateRunFolder(const std::filesystem::path& run_folder,
                                       const std::vector<std::string>& profiles);

struct ResultFolderOptions {
    std::filesystem::path ground_truth;  // folder of GT_<seq>.txt / <seq>.txt, or a dataset folder
    BoxFormat ground_truth_format = BoxFormat::kXYWH;  // of a folder of box files
    std::string ground_truth_note;  // e.g. when the "ground truth" is a reference tracker's output
    std::filesystem::path results;  // one subfolder per tracker
    std::vector<std::string> profiles;
    // Format of the tracker files; default: x1,y1,x2,y2 for the ptb profile (PTB submissions),
    // x,y,w,h otherwise.
    std::optional<BoxFormat> result_format;
    // VOT result folders (<tracker>/<experiment>/<seq>/<seq>_001.txt): the experiment to read
    // when a tracker has several; empty = the only one.
    std::string vot_experiment;
};

// Tracker files are found as <tracker>/<tracker>_<seq>.txt (STC release), <tracker>/<seq>.txt
// (PTB submissions, DAL/DiMP results), <tracker>/<seq>.json (our job result format) or the VOT
// toolkit's <tracker>/[<experiment>/]<seq>/<seq>_001.{txt,bin} (VotResults.h). A tracker
// folder lacking a sequence, or a file whose length differs from the ground truth, is an Error
// naming the file.
ExperimentEvaluation EvaluateResultFolders(const ResultFolderOptions& options);

// Category names in display order: PTB's 11 in the paper's order first, then the rest sorted.
std::vector<std::string> OrderCategories(const std::vector<std::vector<std::string>>& per_sequence);

}  // namespace rgbdbench::harness
