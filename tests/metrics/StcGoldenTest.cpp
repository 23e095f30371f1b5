// Golden test: the OTR paper's STC table from the released per-frame results that ship in
// data/stc (definitions: docs/metrics.md, "STC").
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "metrics/Evaluation.h"

namespace rgbdbench::metrics {
namespace {

namespace fs = std::filesystem;

const fs::path kStcDir = fs::path(RGBDBENCH_DATA_DIR) / "stc";

// A deliberately tiny reader for these files only (the real parser is harness/dataset/BoxFile):
// x,y,w,h separated by commas or tabs, CRLF tolerated, "NaN" rows become NaN boxes (absent).
std::vector<MaybeBox> ReadStcBoxes(const fs::path& path) {
    std::ifstream in(path);
    std::vector<MaybeBox> boxes;
    for (std::string line; std::getline(in, line);) {
        for (char& c : line) c = (c == '\t' || c == ',' || c == '\r') ? ' ' : c;
        std::istringstream fields(line);
        std::string x, y, w, h;
        if (!(fields >> x >> y >> w >> h)) continue;
        boxes.push_back(Box{std::strtod(x.c_str(), nullptr), std::strtod(y.c_str(), nullptr),
                            std::strtod(w.c_str(), nullptr), std::strtod(h.c_str(), nullptr)});
    }
    return boxes;
}

// The 36 sequences with one tracker's results. PT (athlete_move, athlete_static) and OAPF
// (athlete_static) have extra rows after the last ground-truth frame; the protocol scores the
// ground-truth frames only, so results are cut to the ground-truth length.
std::vector<TrackedSequence> LoadStcResults(const std::string& tracker) {
    std::vector<TrackedSequence> sequences;
    for (const auto& entry : fs::directory_iterator(kStcDir / "gt")) {
        const std::string file = entry.path().filename().string();  // GT_<seq>.txt
        TrackedSequence s;
        s.name = file.substr(3, file.size() - 3 - 4);
        s.ground_truth = ReadStcBoxes(entry.path());
        const fs::path dir = kStcDir / "results" / tracker;
        const fs::path prefixed = dir / (tracker + "_" + s.name + ".txt");
        s.prediction = ReadStcBoxes(fs::exists(prefixed) ? prefixed : dir / (s.name + ".txt"));
        if (s.prediction.size() > s.ground_truth.size()) s.prediction.resize(s.ground_truth.size());
        sequences.push_back(std::move(s));
    }
    return sequences;
}

struct StcRow {
    std::string tracker;  // results folder
    double auc;           // expected AUC
    double tolerance;
};

void PrintTo(const StcRow& row, std::ostream* os) { *os << row.tracker; }

class StcTable : public ::testing::TestWithParam<StcRow> {};

TEST_P(StcTable, ReproducesThePaperAuc) {
    const StcRow& row = GetParam();
    const Scores s = EvaluateTracker(GetMetricProfile("stc"), LoadStcResults(row.tracker)).overall;
    EXPECT_EQ(s.sequence_count, 36);
    EXPECT_NEAR(s.auc, row.auc, row.tolerance) << row.tracker;
}

// The paper's table (docs/metrics.md), to its printed 2 decimals. OAPF: the paper prints 0.26 but
// its released results give 0.249 under the same definition as every other row.
INSTANTIATE_TEST_SUITE_P(OtrPaper, StcTable,
                         ::testing::Values(StcRow{"OTR", 0.49, 0.01}, StcRow{"CSR_DCF", 0.45, 0.01},
                                           StcRow{"CADMS", 0.43, 0.01}, StcRow{"STC", 0.40, 0.01},
                                           StcRow{"DSKCF2", 0.39, 0.01}, StcRow{"PT", 0.35, 0.01},
                                           StcRow{"DSKCF1", 0.34, 0.01},
                                           StcRow{"OAPF", 0.249, 0.005}),
                         [](const auto& info) { return info.param.tracker; });

TEST(StcTable, PerSequenceAveragingGivesPublishedOtrNumber) {
    const auto otr = LoadStcResults("OTR");
    EXPECT_NEAR(EvaluateTracker(GetMetricProfile("stc_per_sequence"), otr).overall.auc, 0.506,
                0.0005);  // docs/metrics.md
}

}  // namespace
}  // namespace rgbdbench::metrics
