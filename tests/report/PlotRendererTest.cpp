#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <set>
#include <tuple>

#include "TestEvaluations.h"
#include "XmlCheck.h"
#include "harness/report/PlotRenderer.h"
#include "harness/report/PngCanvas.h"
#include "harness/report/SvgCanvas.h"

namespace rgbdbench::harness {
namespace {

Plot ManyCurves(size_t count) {
    Plot plot;
    plot.id = "many";
    plot.title = "Success plot - overall";
    plot.subtitle = "profile test";
    plot.x_label = "Overlap threshold";
    plot.y_label = "Success rate";
    for (size_t i = 0; i < count; ++i) {
        PlotCurve curve{"tracker_" + std::to_string(i) + " & co [0.5]", {}, {}};
        for (int k = 0; k <= 20; ++k) {
            curve.x.push_back(k / 20.0);
            curve.y.push_back(1.0 - std::pow(k / 20.0, 1.0 + static_cast<double>(i) / 4));
        }
        plot.curves.push_back(curve);
    }
    return plot;
}

TEST(PlotRenderer, SvgIsWellFormedWithOnePolylinePerCurve) {
    const ExperimentEvaluation experiment = report_test::SmallExperiment();
    const Plot plot = *BuildSuccessPlot(experiment, experiment.profiles[0]);
    SvgCanvas canvas;
    RenderPlot(plot, canvas);
    const std::string svg = canvas.Document();
    const report_test::XmlSummary summary = report_test::CheckXml(svg);
    ASSERT_EQ(summary.error, "") << svg;
    EXPECT_EQ(summary.root, "svg");
    EXPECT_EQ(summary.counts.at("polyline"), 2);
    EXPECT_NE(svg.find(">csr&amp;co [0.500]</text>"), std::string::npos);
    EXPECT_NE(svg.find(">Overlap threshold</text>"), std::string::npos);
    EXPECT_NE(svg.find(">Success rate</text>"), std::string::npos);
    // Ticks 0, 0.1, ..., 1 on both axes.
    EXPECT_NE(svg.find(">0.7</text>"), std::string::npos);
    EXPECT_EQ(report_test::CheckXml(canvas.Element()).error, "");
}

TEST(PlotRenderer, TwelveCurvesTwelveDistinctStyles) {
    SvgCanvas canvas;
    RenderPlot(ManyCurves(12), canvas);
    const report_test::XmlSummary summary = report_test::CheckXml(canvas.Document());
    ASSERT_EQ(summary.error, "");
    EXPECT_EQ(summary.counts.at("polyline"), 12);
    std::set<std::tuple<int, int, int>> colors;
    std::set<std::vector<double>> dashes;
    for (size_t i = 0; i < 12; ++i) {
        const Stroke stroke = CurveStroke(i, 2);
        colors.insert({stroke.color.r, stroke.color.g, stroke.color.b});
        dashes.insert(stroke.dash_px);
    }
    EXPECT_EQ(colors.size(), 12u);
    EXPECT_EQ(dashes.size(), 4u);
}

TEST(PlotRenderer, NiceTicks) {
    const std::vector<double> unit = NiceTicks(0, 1, 10);
    ASSERT_EQ(unit.size(), 11u);
    EXPECT_NEAR(unit[3], 0.3, 1e-12);
    EXPECT_EQ(NiceTicks(0, 50, 10),
              (std::vector<double>{0, 5, 10, 15, 20, 25, 30, 35, 40, 45, 50}));
    EXPECT_EQ(NiceTicks(0, 20, 10).size(), 11u);
    EXPECT_THROW(NiceTicks(1, 1, 10), std::invalid_argument);
}

TEST(PngCanvas, DecodesAtScaledSize) {
    PngCanvas canvas(2.0);
    canvas.Begin(100, 50);
    canvas.DrawLine(Point{10, 10}, Point{90, 40}, Stroke{Color{255, 0, 0}, 2, {}});
    const std::vector<std::uint8_t> bytes = canvas.EncodePng();
    const cv::Mat decoded = cv::imdecode(bytes, cv::IMREAD_COLOR);
    ASSERT_FALSE(decoded.empty());
    EXPECT_EQ(decoded.cols, 200);
    EXPECT_EQ(decoded.rows, 100);
    EXPECT_EQ(decoded.at<cv::Vec3b>(50, 100), cv::Vec3b(0, 0, 255));  // on the red line
    EXPECT_EQ(decoded.at<cv::Vec3b>(90, 10), cv::Vec3b(255, 255, 255));
}

TEST(PngCanvas, RenderedPlotShowsTheFirstCurveColor) {
    PngCanvas canvas;
    RenderPlot(ManyCurves(3), canvas);
    const cv::Mat decoded = cv::imdecode(canvas.EncodePng(), cv::IMREAD_COLOR);
    ASSERT_EQ(decoded.size(), canvas.Image().size());
    EXPECT_GT(decoded.cols, 1000);  // 480 px of axes at scale 2, plus margins and legend
    const Color first = CurveStroke(0, 2).color;
    cv::Mat mask;
    cv::inRange(decoded, cv::Scalar(first.b, first.g, first.r),
                cv::Scalar(first.b, first.g, first.r), mask);
    EXPECT_GT(cv::countNonZero(mask), 500);
}

}  // namespace
}  // namespace rgbdbench::harness
