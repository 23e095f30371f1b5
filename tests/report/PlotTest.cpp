#include <gtest/gtest.h>

#include "TestEvaluations.h"
#include "harness/report/Plot.h"

namespace rgbdbench::harness {
namespace {

std::vector<std::string> Labels(const Plot& plot) {
    std::vector<std::string> labels;
    for (const PlotCurve& curve : plot.curves) labels.push_back(curve.label);
    return labels;
}

// SmallExperiment with the worse variant first, so that sorting shows.
ExperimentEvaluation WorseFirst() {
    ExperimentEvaluation experiment = report_test::SmallExperiment();
    auto& variants = experiment.profiles[0].variants;
    std::swap(variants[0], variants[1]);
    return experiment;
}

TEST(Plot, SuccessLegendIsNameAndAucSortedByAucDescending) {
    const ExperimentEvaluation experiment = WorseFirst();
    const auto plot = BuildSuccessPlot(experiment, experiment.profiles[0]);
    ASSERT_TRUE(plot);
    // The failed variant has no curve and no entry.
    EXPECT_EQ(Labels(*plot), (std::vector<std::string>{"otr_1 [0.600]", "csr&co [0.500]"}));
    EXPECT_EQ(plot->id, "ptb_success_overall");
    EXPECT_EQ(plot->curves[0].x, (std::vector<double>{0.0, 0.5, 1.0}));
    EXPECT_EQ(plot->curves[0].y, (std::vector<double>{1.0, 0.6, 0.0}));
    EXPECT_EQ(plot->x_label, "Overlap threshold");
}

TEST(Plot, PrecisionLegendIsNameAndPrecisionAt20PerCategory) {
    const ExperimentEvaluation experiment = WorseFirst();
    const auto plot = BuildPrecisionPlot(experiment, experiment.profiles[0], "human");
    ASSERT_TRUE(plot);
    EXPECT_EQ(Labels(*plot), (std::vector<std::string>{"otr_1 [0.950]", "csr&co [0.750]"}));
    EXPECT_EQ(plot->id, "ptb_precision_human");
    EXPECT_EQ(plot->category, "human");
    EXPECT_DOUBLE_EQ(plot->x_max, 20.0);
}

TEST(Plot, MarksIncompleteAndPublishedVariantsInAscii) {
    ExperimentEvaluation experiment = report_test::SmallExperiment();
    auto& variants = experiment.profiles[0].variants;
    variants[0].jobs_failed = 1;
    variants[1].published = true;
    const auto plot = BuildSuccessPlot(experiment, experiment.profiles[0]);
    EXPECT_EQ(Labels(*plot),
              (std::vector<std::string>{"otr_1 (incomplete) [0.600]", "csr&co (paper) [0.500]"}));
}

TEST(Plot, NoPlotWithoutThresholds) {
    ExperimentEvaluation experiment = report_test::SmallExperiment();
    experiment.profiles[0].profile.precision_thresholds_px.clear();
    EXPECT_FALSE(BuildPrecisionPlot(experiment, experiment.profiles[0]));
    EXPECT_TRUE(BuildSuccessPlot(experiment, experiment.profiles[0]));
    // Success and precision overall; success per category (human, rigid).
    EXPECT_EQ(BuildProfilePlots(experiment, experiment.profiles[0]).size(), 3u);
}

TEST(Plot, CurveOfTheWrongLengthNamesTheVariant) {
    ExperimentEvaluation experiment = report_test::SmallExperiment();
    experiment.profiles[0].variants[1].evaluation.overall.success_curve.pop_back();
    try {
        BuildSuccessPlot(experiment, experiment.profiles[0]);
        FAIL() << "no exception";
    } catch (const std::invalid_argument& error) {
        EXPECT_NE(std::string(error.what()).find("csr&co"), std::string::npos) << error.what();
    }
}

TEST(Plot, ProfilePlotsOverallThenPerCategory) {
    const ExperimentEvaluation experiment = report_test::SmallExperiment();
    std::vector<std::string> ids;
    for (const Plot& plot : BuildProfilePlots(experiment, experiment.profiles[0])) {
        ids.push_back(plot.id);
    }
    EXPECT_EQ(ids, (std::vector<std::string>{"ptb_success_overall", "ptb_precision_overall",
                                             "ptb_success_human", "ptb_precision_human",
                                             "ptb_success_rigid", "ptb_precision_rigid"}));
}

}  // namespace
}  // namespace rgbdbench::harness
