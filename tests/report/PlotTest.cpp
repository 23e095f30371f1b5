#include <gtest/gtest.h>

#include <map>
#include <set>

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

// Issue 14, case 6: "a/b", "a_b" and "a b" once all became ptb_success_a_b.svg, each plot
// overwriting the one before, with three links to the last.
TEST(Plot, CategoriesThatSanitiseAlikeGetOneFileEach) {
    ExperimentEvaluation experiment = report_test::SmallExperiment();
    experiment.categories = {"a/b", "a_b", "a b", "overall"};
    for (VariantEvaluation& variant : experiment.profiles[0].variants) {
        if (variant.jobs_done == 0) continue;
        for (const std::string& category : experiment.categories)
            variant.evaluation.per_category[category] = variant.evaluation.overall;
    }
    std::set<std::string> ids;
    std::map<std::string, std::string> success_of;  // category -> plot id
    for (const Plot& plot : BuildProfilePlots(experiment, experiment.profiles[0])) {
        EXPECT_TRUE(ids.insert(plot.id).second) << "two plots would be written to " << plot.id;
        if (plot.id.find("_success_") != std::string::npos) success_of[plot.category] = plot.id;
    }
    EXPECT_EQ(ids.size(), 10u);  // success and precision: overall and four categories
    EXPECT_EQ(success_of.at("a/b"), "ptb_success_a_b");
    EXPECT_EQ(success_of.at("a_b"), "ptb_success_a_b-2");
    EXPECT_EQ(success_of.at("a b"), "ptb_success_a_b-3");
    EXPECT_EQ(success_of.at(""), "ptb_success_overall");
    EXPECT_EQ(success_of.at("overall"), "ptb_success_overall-2");
}

// Issue 14: 3000 variants drew 3000 curves and a 64 MB PNG legend.
TEST(Plot, DrawsTheBestVariantsOnlyAndSaysSo) {
    ExperimentEvaluation experiment = report_test::SmallExperiment();
    auto& variants = experiment.profiles[0].variants;
    variants.clear();
    for (int i = 0; i < 50; ++i)
        variants.push_back(
            report_test::TestVariant("v" + std::to_string(i), 0.5, 0.01 * i, 0.5, 1));
    const auto plot = BuildSuccessPlot(experiment, experiment.profiles[0]);
    ASSERT_TRUE(plot);
    ASSERT_EQ(plot->curves.size(), kMaxPlotCurves);
    EXPECT_EQ(plot->curves.front().label, "v49 [0.490]");
    EXPECT_EQ(plot->curves.back().label, "v30 [0.300]");
    EXPECT_NE(plot->subtitle.find("the 20 best of 50 variants"), std::string::npos)
        << plot->subtitle;
    variants.resize(kMaxPlotCurves);
    EXPECT_EQ(BuildSuccessPlot(experiment, experiment.profiles[0])->subtitle, "profile ptb");
}

}  // namespace
}  // namespace rgbdbench::harness
