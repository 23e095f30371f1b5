// The report entry points the CLI calls: the files of a report, and the tables on the console.
#pragma once

#include <filesystem>
#include <ostream>
#include <vector>

#include "harness/eval/ExperimentEvaluation.h"

namespace rgbdbench::harness {

// Writes the report of `experiment` into out_dir (created if needed), each file atomically:
//   report.md                      every table (GitHub Markdown) and the overall plots
//   tables/<id>.csv, tables/<id>.tex   each table (RFC 4180 CSV; LaTeX booktabs)
//   tables.json                    every table as data
//   evaluation.json                ExperimentToJson(experiment)
//   plots/<id>.svg, plots/<id>.png success and precision plots, overall and per category
//   index.html                     self-contained page: all tables, plots inlined as SVG
// The numbers are computed once (BuildReportTables, BuildProfilePlots) and every file renders
// them. Returns the paths written, in the order written (index.html last). Throws
// std::runtime_error naming the file when one cannot be written.
std::vector<std::filesystem::path> WriteReport(const ExperimentEvaluation& experiment,
                                               const std::filesystem::path& out_dir);

// Prints the overall and per-category tables of every profile as aligned plain text (the
// per-sequence tables are in the report files).
void PrintReport(const ExperimentEvaluation& experiment, std::ostream& out);

}  // namespace rgbdbench::harness
