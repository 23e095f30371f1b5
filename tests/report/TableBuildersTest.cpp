#include <gtest/gtest.h>

#include <algorithm>

#include "TestEvaluations.h"
#include "harness/report/TableBuilders.h"

namespace rgbdbench::harness {
namespace {

using report_test::SmallExperiment;
using report_test::TestProfile;
using report_test::TestScores;
using report_test::TestVariant;

std::vector<std::string> Texts(const Row& row) {
    std::vector<std::string> texts;
    for (const Cell& cell : row.cells) texts.push_back(cell.text);
    return texts;
}

std::vector<std::string> Headers(const Table& table) {
    std::vector<std::string> headers;
    for (const Column& column : table.columns) headers.push_back(column.header);
    return headers;
}

VariantEvaluation CategoryVariant(const std::string& name, double rigid, double animal,
                                  double human) {
    VariantEvaluation variant = TestVariant(name, 0.5, 0.5, 0.5, 10);
    variant.evaluation.per_category["rigid"] = TestScores(rigid, 0.5, 0.5);
    variant.evaluation.per_category["animal"] = TestScores(animal, 0.5, 0.5);
    variant.evaluation.per_category["human"] = TestScores(human, 0.5, 0.5);
    return variant;
}

// Literal per-category success rates with ties:
//          rigid  animal  human   ranks     avg
//   A      0.80   0.50    0.70    1 3 2     2.00
//   B      0.80   0.60    0.60    1 1 4     2.00
//   C      0.70   0.60    0.90    3 1 1     1.67
//   D      0.60   0.40    0.70    4 4 2     3.33
//   E      0.99   0.99    0.99    (1 of 2 jobs failed: shown, not ranked)
ExperimentEvaluation TiedCategories() {
    ExperimentEvaluation experiment;
    experiment.categories = {"rigid", "animal", "human"};
    VariantEvaluation incomplete = CategoryVariant("E", 0.99, 0.99, 0.99);
    incomplete.jobs_done = 1;
    incomplete.jobs_failed = 1;
    incomplete.failed_sequences = {"seq_x"};
    experiment.profiles.push_back(ProfileEvaluation{
        TestProfile(),
        {CategoryVariant("A", 0.8, 0.5, 0.7), CategoryVariant("B", 0.8, 0.6, 0.6),
         CategoryVariant("C", 0.7, 0.6, 0.9), CategoryVariant("D", 0.6, 0.4, 0.7), incomplete}});
    return experiment;
}

TEST(CategoryRankTable, CompetitionRanksWithTiesAndAverageRank) {
    const ExperimentEvaluation experiment = TiedCategories();
    const auto table =
        BuildCategoryRankTable(experiment, experiment.profiles[0], TableScore::kSuccessRate);
    ASSERT_TRUE(table);
    EXPECT_EQ(Headers(*table),
              (std::vector<std::string>{"Variant", "Avg. Rank", "rigid", "animal", "human"}));
    ASSERT_EQ(table->rows.size(), 5u);
    // Sorted by Avg. Rank; A and B tie and keep their order; E is last and unranked.
    EXPECT_EQ(Texts(table->rows[0]),
              (std::vector<std::string>{"C", "1.67", "0.700 (3)", "0.600 (1)", "0.900 (1)"}));
    EXPECT_EQ(Texts(table->rows[1]),
              (std::vector<std::string>{"A", "2.00", "0.800 (1)", "0.500 (3)", "0.700 (2)"}));
    EXPECT_EQ(Texts(table->rows[2]),
              (std::vector<std::string>{"B", "2.00", "0.800 (1)", "0.600 (1)", "0.600 (4)"}));
    EXPECT_EQ(Texts(table->rows[3]),
              (std::vector<std::string>{"D", "3.33", "0.600 (4)", "0.400 (4)", "0.700 (2)"}));
    EXPECT_EQ(Texts(table->rows[4]),
              (std::vector<std::string>{std::string("E") + kIncompleteMarker, "n/a", "0.990 (-)",
                                        "0.990 (-)", "0.990 (-)"}));
    EXPECT_TRUE(table->rows[4].incomplete);
}

TEST(CategoryRankTable, BestMarksFollowRankOneAndSkipTheUnranked) {
    const ExperimentEvaluation experiment = TiedCategories();
    const Table table =
        *BuildCategoryRankTable(experiment, experiment.profiles[0], TableScore::kSuccessRate);
    auto best = [&](size_t row, size_t column) { return table.rows[row].cells[column].best; };
    EXPECT_TRUE(best(0, 1));  // C has the best Avg. Rank
    EXPECT_FALSE(best(1, 1));
    EXPECT_TRUE(best(1, 2) && best(2, 2) && !best(0, 2));  // rigid: A and B tie
    EXPECT_TRUE(best(0, 3) && best(2, 3) && !best(1, 3));  // animal: B and C tie
    EXPECT_FALSE(best(4, 2) || best(4, 3) || best(4, 4));  // E's 0.99 is not comparable
}

TEST(CategoryRankTable, AucVariantForStcAttributes) {
    ExperimentEvaluation experiment = TiedCategories();
    experiment.profiles[0].profile.name = "stc";
    const ProfileEvaluation& profile = experiment.profiles[0];
    EXPECT_EQ(PrimaryScore(profile.profile), TableScore::kAuc);
    const Table table = *BuildCategoryRankTable(experiment, profile, TableScore::kAuc);
    EXPECT_EQ(table.title, "AUC per category (profile stc)");
    // All AUCs are 0.5: every complete variant ties at rank 1.
    EXPECT_EQ(table.rows[0].cells[2].text, "0.500 (1)");
    EXPECT_EQ(table.rows[3].cells[1].text, "1.00");
}

TEST(CategoryRankTable, NoneWithoutCategoryScores) {
    ExperimentEvaluation experiment = SmallExperiment();
    for (auto& variant : experiment.profiles[0].variants) variant.evaluation.per_category.clear();
    EXPECT_FALSE(BuildCategoryRankTable(experiment, experiment.profiles[0], TableScore::kAuc));
}

TEST(OverallTable, FailedJobsReadFailedNeverZero) {
    const ExperimentEvaluation experiment = SmallExperiment();
    const Table table = BuildOverallTable(experiment, experiment.profiles[0]);
    EXPECT_EQ(Headers(table),
              (std::vector<std::string>{"Variant", "Success@0.5", "Avg. overlap", "AUC", "P@20px",
                                        "Type I err.", "Type II err.", "FPS", "Failed jobs"}));
    const Row& broken = table.rows[2];
    EXPECT_EQ(Texts(broken),
              (std::vector<std::string>{"broken", "failed", "failed", "failed", "failed", "failed",
                                        "failed", "failed", "2 of 2"}));
    for (size_t c = 1; c + 1 < broken.cells.size(); ++c) {
        EXPECT_FALSE(broken.cells[c].value) << "column " << c;
    }
    const auto& notes = table.notes;
    EXPECT_NE(std::find(notes.begin(), notes.end(), "broken: 2 of 2 jobs failed (a, b); no scores"),
              notes.end());
}

// Issue 14: the same reason for 12 failed jobs was printed 12 times under every table.
TEST(OverallTable, EachDistinctFailureReasonIsNamedOnceWithItsSequences) {
    ExperimentEvaluation experiment = SmallExperiment();
    VariantEvaluation& broken = experiment.profiles[0].variants[2];
    broken.jobs_failed = 12;
    broken.failed_sequences.clear();
    for (int i = 0; i < 12; ++i) {
        broken.failed_sequences.push_back("s" + std::to_string(i));
        broken.failure_reasons.push_back(i == 5 ? "crashed at frame 4" : "create failed: no table");
    }
    const Table table = BuildOverallTable(experiment, experiment.profiles[0]);
    std::string note;
    for (const std::string& n : table.notes)
        if (n.rfind("broken:", 0) == 0) note = n;
    EXPECT_EQ(note,
              "broken: 12 of 12 jobs failed: create failed: no table (11 sequences: s0, s1, s2, "
              "s3, s4, s6, s7, s8, ... (3 more)); crashed at frame 4 (s5); no scores");
}

TEST(OverallTable, PublishedRowsAreMarkedAndTheirMissingNumbersAreNotAvailable) {
    ExperimentEvaluation experiment = SmallExperiment();
    VariantEvaluation paper;
    paper.variant = "OTR";
    paper.published = true;
    paper.evaluation.overall.success_rate = 0.77;  // the only number the paper gives
    experiment.profiles[0].variants.push_back(paper);
    const Table table = BuildOverallTable(experiment, experiment.profiles[0]);
    const Row& row = table.rows.back();
    EXPECT_TRUE(row.published);
    EXPECT_EQ(Texts(row),
              (std::vector<std::string>{std::string("OTR") + kPublishedMarker, "0.770", "n/a",
                                        "n/a", "n/a", "n/a", "n/a", "n/a", "0"}));
    EXPECT_NE(
        std::find_if(table.notes.begin(), table.notes.end(),
                     [](const std::string& note) { return note.rfind(kPublishedMarker, 0) == 0; }),
        table.notes.end());
}

TEST(OverallTable, ColumnsFollowTheProfile) {
    ExperimentEvaluation experiment = SmallExperiment();
    ProfileEvaluation& profile = experiment.profiles[0];
    profile.profile = TestProfile("vot_lt");
    profile.profile.precision_thresholds_px.clear();
    EXPECT_EQ(Headers(BuildOverallTable(experiment, profile)),
              (std::vector<std::string>{"Variant", "Success@0.5", "Avg. overlap", "AUC", "LT Pr",
                                        "LT Re", "LT F", "FPS", "Failed jobs"}));
}

TEST(OverallTable, NoFpsColumnWhenNothingWasTimed) {
    ExperimentEvaluation experiment = SmallExperiment();
    for (auto& variant : experiment.profiles[0].variants) variant.fps = 0;
    const Table table = BuildOverallTable(experiment, experiment.profiles[0]);
    const auto headers = Headers(table);
    EXPECT_EQ(std::find(headers.begin(), headers.end(), "FPS"), headers.end());
    EXPECT_EQ(headers.back(), "Failed jobs");
    EXPECT_EQ(table.rows[0].cells.size(), headers.size());
}

TEST(ReportTables, EveryTableCarriesTheProfileAndTheReferenceGroundTruthNote) {
    ExperimentEvaluation experiment = SmallExperiment();
    experiment.ground_truth_note = "DAL's output on bag1";
    const auto all = BuildReportTables(experiment);
    ASSERT_EQ(all.size(), 1u);
    ASSERT_TRUE(all[0].per_category && all[0].per_sequence);
    for (const Table* table : {&all[0].overall, &*all[0].per_category, &*all[0].per_sequence}) {
        const auto& notes = table->notes;
        EXPECT_EQ(notes[0], "Metric profile 'ptb': test profile, IoU >= 0.5") << table->id;
        EXPECT_NE(std::find(notes.begin(), notes.end(),
                            "Ground truth is a reference tracker's output, not annotation: "
                            "DAL's output on bag1"),
                  notes.end())
            << table->id;
    }
}

TEST(SequenceTable, FailedSequencesReadFailedAndTheBestOfEachSequenceIsMarked) {
    ExperimentEvaluation experiment = SmallExperiment();
    VariantEvaluation& csr = experiment.profiles[0].variants[1];
    csr.jobs_failed = 1;
    csr.jobs_done = 1;
    csr.failed_sequences = {"b"};
    csr.evaluation.per_sequence.erase("b");
    const Table table =
        *BuildSequenceTable(experiment, experiment.profiles[0], TableScore::kSuccessRate);
    EXPECT_EQ(Headers(table),
              (std::vector<std::string>{"Sequence", "otr_1",
                                        std::string("csr&co") + kIncompleteMarker, "broken"}));
    EXPECT_EQ(Texts(table.rows[0]), (std::vector<std::string>{"a", "0.900", "0.700", "failed"}));
    EXPECT_EQ(Texts(table.rows[1]), (std::vector<std::string>{"b", "0.500", "failed", "failed"}));
    EXPECT_TRUE(table.rows[0].cells[1].best);
    EXPECT_TRUE(table.rows[1].cells[1].best);
    EXPECT_FALSE(table.rows[1].cells[2].best);
}

// Literal per-dataset success rates (three renderings of one suite):
//          s1     s2      s3      mean   sd      diff. vs A (mean, sd)   higher on
//   C      0.90   failed  0.90    (1 of its jobs on s2 failed: n/a)
//   A      0.70   0.60    0.80    0.700  0.100   (reference)
//   B      0.65   0.62    0.71    0.660  0.046   -0.05 +0.02 -0.09: -0.040, 0.056   1 of 3
//   P      (a paper's row: no per-dataset scores, left out)
ExperimentEvaluation ThreeSeeds() {
    ExperimentEvaluation experiment;
    experiment.datasets = {"s1", "s2", "s3"};
    auto seeded = [](const std::string& name, std::vector<double> success) {
        VariantEvaluation variant = TestVariant(name, 0.5, 0.5, 0.5, 10);
        for (size_t d = 0; d < success.size(); ++d)
            if (success[d] >= 0)
                variant.per_dataset["s" + std::to_string(d + 1)] = TestScores(success[d], 0.5, 0.5);
        return variant;
    };
    VariantEvaluation incomplete = seeded("C", {0.9, -1, 0.9});
    incomplete.jobs_failed = 1;
    incomplete.failed_sequences = {"s2/x"};
    incomplete.failed_per_dataset["s2"] = 1;
    VariantEvaluation paper = TestVariant("P", 0.9, 0.9, 0.9, 0);
    paper.published = true;
    experiment.profiles.push_back(ProfileEvaluation{
        TestProfile(),
        {incomplete, seeded("A", {0.7, 0.6, 0.8}), seeded("B", {0.65, 0.62, 0.71}), paper}});
    return experiment;
}

TEST(DatasetTable, MeanSpreadAndPairedDifferencesOverDatasets) {
    const ExperimentEvaluation experiment = ThreeSeeds();
    const auto table =
        BuildDatasetTable(experiment, experiment.profiles[0], TableScore::kSuccessRate);
    ASSERT_TRUE(table);
    EXPECT_EQ(table->id, "ptb_per_dataset");
    EXPECT_EQ(Headers(*table),
              (std::vector<std::string>{"Variant", "s1", "s2", "s3", "Mean", "SD", "Diff. vs A",
                                        "SD of diff.", "Higher on"}));
    ASSERT_EQ(table->rows.size(), 3u);  // the paper's row is left out
    EXPECT_EQ(Texts(table->rows[0]),
              (std::vector<std::string>{std::string("C") + kIncompleteMarker, "0.900", "1 failed",
                                        "0.900", "n/a", "n/a", "n/a", "n/a", "n/a"}));
    EXPECT_EQ(Texts(table->rows[1]),
              (std::vector<std::string>{"A", "0.700", "0.600", "0.800", "0.700", "0.100", "(ref.)",
                                        "(ref.)", "(ref.)"}));
    EXPECT_EQ(Texts(table->rows[2]),
              (std::vector<std::string>{"B", "0.650", "0.620", "0.710", "0.660", "0.046", "-0.040",
                                        "0.056", "1 of 3"}));
    // The incomplete row is never best; A has the best mean and s1, s3; B the best s2.
    EXPECT_FALSE(table->rows[0].cells[1].best);
    EXPECT_TRUE(table->rows[1].cells[4].best);
    EXPECT_TRUE(table->rows[2].cells[2].best);
    const auto& notes = table->notes;
    EXPECT_NE(std::find(notes.begin(), notes.end(),
                        "1 variant(s) without per-dataset scores (a paper's numbers) are not "
                        "listed."),
              notes.end());
}

TEST(DatasetTable, APositiveDifferenceIsSignedAndTiesAreNotHigher) {
    ExperimentEvaluation experiment = ThreeSeeds();
    auto& variants = experiment.profiles[0].variants;
    variants.erase(variants.begin());                     // A is first and the reference either way
    variants[1].per_dataset["s1"].success_rate = 0.7002;  // ties A's 0.700 as shown
    variants[1].per_dataset["s2"].success_rate = 0.9;
    variants[1].per_dataset["s3"].success_rate = 0.9;
    const auto table =
        BuildDatasetTable(experiment, experiment.profiles[0], TableScore::kSuccessRate);
    ASSERT_TRUE(table);
    EXPECT_EQ(table->rows[1].cells[6].text, "+0.133");
    EXPECT_EQ(table->rows[1].cells[8].text, "2 of 3");
}

TEST(DatasetTable, AFailedVariantReadsFailedAndOneCompleteVariantHasNoDifferences) {
    ExperimentEvaluation experiment = ThreeSeeds();
    auto& variants = experiment.profiles[0].variants;
    VariantEvaluation broken;
    broken.variant = "broken";
    broken.jobs_failed = 3;
    broken.failed_per_dataset = {{"s1", 1}, {"s2", 1}, {"s3", 1}};
    variants = {variants[1], broken};  // A, and a variant whose every job failed
    const auto table =
        BuildDatasetTable(experiment, experiment.profiles[0], TableScore::kSuccessRate);
    ASSERT_TRUE(table);
    EXPECT_EQ(Headers(*table),
              (std::vector<std::string>{"Variant", "s1", "s2", "s3", "Mean", "SD"}));
    EXPECT_EQ(Texts(table->rows[1]), (std::vector<std::string>{"broken", "1 failed", "1 failed",
                                                               "1 failed", "n/a", "n/a"}));
    EXPECT_TRUE(table->rows[0].cells[4].best);
}

TEST(DatasetTable, NoneWithOneDataset) {
    ExperimentEvaluation experiment = ThreeSeeds();
    experiment.datasets = {"s1"};
    EXPECT_FALSE(BuildDatasetTable(experiment, experiment.profiles[0], TableScore::kSuccessRate));
    EXPECT_FALSE(BuildReportTables(report_test::SmallExperiment())[0].per_dataset);
}

}  // namespace
}  // namespace rgbdbench::harness
