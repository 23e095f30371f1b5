// Numbers copied from papers, shown beside ours and marked as published (never mistaken for a
// result computed here). A published-results file (configs/published/*.json, format in
// docs/configs.md "Published numbers") holds tables; a report names one as "FILE#TABLE".
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "harness/eval/ExperimentEvaluation.h"

namespace rgbdbench::harness {

// The one score a published table gives per cell.
enum class PublishedScore { kSuccessRate, kAverageOverlap, kAuc, kPrecision };

struct PublishedRow {
    std::string tracker;                 // as the paper names it, e.g. "ca3dms+toh"
    std::optional<double> overall;       // the overall score; nullopt when the paper gives none
    std::optional<double> average_rank;  // as printed (PTB); for checking only
    std::map<std::string, double> per_category;    // category / attribute -> score
    std::map<std::string, int> per_category_rank;  // as printed; for checking only
};

// Invariant (checked by the reader): every row's per_category keys are in `categories`, and every
// score is in [0, 1].
struct PublishedTable {
    std::string id;       // e.g. "ptb_table1"
    std::string source;   // the paper, from the file
    std::string caption;  // e.g. "Table 1: PTB evaluation set, PTB protocol"
    std::string profile;  // the metric profile its numbers correspond to, e.g. "ptb"
    PublishedScore score = PublishedScore::kSuccessRate;
    std::string data;                     // what the numbers were computed on
    std::vector<std::string> categories;  // column order
    std::vector<PublishedRow> rows;
};

// "configs/published/otr_cvpr2019.json#ptb_table1" -> file and table id. Throws Error when the
// '#TABLE' part is missing.
struct PublishedReference {
    std::filesystem::path file;
    std::string table;
};
PublishedReference ParsePublishedReference(const std::string& text);

// Every table of a published-results file. Throws Error naming the file and JSON path for
// unknown keys, wrong types, scores outside [0, 1], unknown categories and repeated ids.
std::vector<PublishedTable> ReadPublishedTables(const std::filesystem::path& file);
// The table `reference.table` of `reference.file`; Error listing the ids when it is not there.
PublishedTable ReadPublishedTable(const PublishedReference& reference);

// Adds the table's rows as published variants to the profile of the same name, and a note
// saying where the numbers come from and what they were computed on. When the experiment has no
// category list, the table's categories become it (so that they show in the paper's order).
// When the experiment does not compute that profile, only a note says the table was left out.
void AddPublishedTable(ExperimentEvaluation& experiment, const PublishedTable& table);

}  // namespace rgbdbench::harness
