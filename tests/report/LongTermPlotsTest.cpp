// The precision-recall and F-score plots of the long-term profiles.
#include "harness/report/LongTermPlots.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "TestEvaluations.h"
#include "harness/report/PlotRenderer.h"
#include "harness/report/SvgCanvas.h"

namespace rgbdbench::harness {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// A toolkit-style curve: +inf first (nothing selected), a NaN F the plots must skip, -inf last.
metrics::LongTermCurve Curve(double best_f) {
    metrics::LongTermCurve curve;
    curve.thresholds = {kInf, 0.9, 0.5, -kInf};
    curve.precision = {1.0, 0.9, 0.6, 0.5};
    curve.recall = {0.0, 0.3, kInf, 0.7};
    curve.f = {0.0, best_f, std::nan(""), 0.58};
    return curve;
}

ExperimentEvaluation LongTermExperiment() {
    ExperimentEvaluation experiment = report_test::SmallExperiment();
    ProfileEvaluation& profile = experiment.profiles[0];
    profile.profile = report_test::TestProfile("vot_lt_toolkit");
    auto& variants = profile.variants;  // otr_1, csr&co, broken (all jobs failed)
    variants[0].evaluation.overall.lt_f = 0.45;
    variants[0].evaluation.overall.lt_curve = Curve(0.45);
    variants[1].evaluation.overall.lt_f = 0.6;
    variants[1].evaluation.overall.lt_curve = Curve(0.6);
    variants[2].evaluation.overall.lt_curve = Curve(0.9);  // failed: never drawn
    return experiment;
}

TEST(LongTermPlots, PrecisionRecallAndFScoreSortedByF) {
    const ExperimentEvaluation experiment = LongTermExperiment();
    const std::vector<Plot> plots = BuildLongTermPlots(experiment, experiment.profiles[0]);
    ASSERT_EQ(plots.size(), 2u);
    const Plot& pr = plots[0];
    EXPECT_EQ(pr.id, "vot_lt_toolkit_pr_overall");
    EXPECT_EQ(pr.x_label, "Tracking recall");
    ASSERT_EQ(pr.curves.size(), 2u);
    EXPECT_EQ(pr.curves[0].label, "csr&co [0.600]");
    EXPECT_EQ(pr.curves[1].label, "otr_1 [0.450]");
    // The point with an infinite recall is left out.
    EXPECT_EQ(pr.curves[0].x, (std::vector<double>{0.0, 0.3, 0.7}));
    EXPECT_EQ(pr.curves[0].y, (std::vector<double>{1.0, 0.9, 0.5}));
    const Plot& f = plots[1];
    EXPECT_EQ(f.id, "vot_lt_toolkit_f_overall");
    // Normalized threshold: rank / (n - 1); the NaN F is left out.
    EXPECT_EQ(f.curves[0].x, (std::vector<double>{0.0, 1.0 / 3.0, 1.0}));
    EXPECT_EQ(f.curves[0].y, (std::vector<double>{0.0, 0.6, 0.58}));
    SvgCanvas svg;
    RenderPlot(f, svg);  // renders: no NaN reaches the canvas
    EXPECT_EQ(svg.Document().find("nan"), std::string::npos);
}

TEST(LongTermPlots, OnlyTheLongTermProfilesHaveThem) {
    ExperimentEvaluation experiment = LongTermExperiment();
    size_t long_term = 0;
    for (const Plot& plot : BuildProfilePlots(experiment, experiment.profiles[0]))
        long_term +=
            plot.id.find("_pr_") != std::string::npos || plot.id.find("_f_") != std::string::npos;
    EXPECT_EQ(long_term, 2u);  // overall; the categories have no long-term curves here
    experiment.profiles[0].profile = report_test::TestProfile("ptb");
    for (const Plot& plot : BuildProfilePlots(experiment, experiment.profiles[0]))
        EXPECT_EQ(plot.id.find("_pr_"), std::string::npos) << plot.id;
}

}  // namespace
}  // namespace rgbdbench::harness
