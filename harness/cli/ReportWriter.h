// Writing a run's report folder: tables, plots and HTML when there is ground truth, and always
// the PTB submission folder. Shared by `run` (after running) and `report`.
#pragma once

#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "harness/eval/ExperimentEvaluation.h"

namespace rgbdbench::cli {

// Returns false when nothing could be scored (no ground truth); the submission is still written.
// `published`: "FILE#TABLE" references whose rows are shown beside ours, marked as published
// (empty: the tables the run's config asked for, recorded in its manifest).
bool WriteRunReport(const std::filesystem::path& run_folder, const std::filesystem::path& out,
                    const std::vector<std::string>& profiles,
                    const std::vector<std::string>& published, bool print_tables,
                    std::ostream& log);

// Adds every "FILE#TABLE" of `published` to the evaluation (harness::AddPublishedTable).
void AddPublishedTables(harness::ExperimentEvaluation& evaluation,
                        const std::vector<std::string>& published);

}  // namespace rgbdbench::cli
