// The plot model: success plots (success rate vs overlap threshold) and precision plots
// (precision vs centre-error threshold), overall and per category, as OTB and the paper draw
// them. Rendered by PlotRenderer on any Canvas (SVG, PNG).
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "harness/eval/ExperimentEvaluation.h"

namespace rgbdbench::harness {

// Invariant: x.size() == y.size().
struct PlotCurve {
    std::string label;  // legend entry, e.g. "otr [0.494]"
    std::vector<double> x, y;
};

struct Plot {
    std::string id;        // file stem, e.g. "ptb_success_overall"
    std::string title;     // "Success plot - overall"
    std::string subtitle;  // the profile, and the reference ground truth when there is one
    std::string category;  // the category plotted; "" = all sequences
    std::string x_label, y_label;
    double x_min = 0, x_max = 1, y_min = 0, y_max = 1;
    std::vector<PlotCurve> curves;  // in legend order (best first)
};

// At most this many curves in one plot: the best ones (the subtitle says "the 20 best of N").
constexpr std::size_t kMaxPlotCurves = 20;

// Success plot of the profile's variants on `category` ("" = all sequences): one curve per
// variant with a success curve, legend "name [AUC]", sorted by AUC descending (the best
// kMaxPlotCurves of them). nullopt when the
// profile has no success thresholds or no variant has a curve there. Throws
// std::invalid_argument naming the variant when a curve's length differs from the thresholds'.
std::optional<Plot> BuildSuccessPlot(const ExperimentEvaluation& experiment,
                                     const ProfileEvaluation& profile,
                                     const std::string& category = "");
// The same for precision vs centre-error threshold (px), legend "name [P@20]".
std::optional<Plot> BuildPrecisionPlot(const ExperimentEvaluation& experiment,
                                       const ProfileEvaluation& profile,
                                       const std::string& category = "");

// Every plot of a profile: success and precision, overall and per experiment category; for the
// long-term profiles also precision-recall and F-score (LongTermPlots.h).
// The variant's scores on `category` ("" = overall), or nullptr when it has none there.
const metrics::Scores* ScoresOf(const VariantEvaluation& variant, const std::string& category);

// A variant's legend name: "(paper)" and "(incomplete)" spelled out (PNG text is ASCII).
std::string LegendName(const VariantEvaluation& variant);
// `text` with everything but letters, digits, '-' and '_' replaced by '_' (plot file ids).
std::string FileSafe(const std::string& text);

std::vector<Plot> BuildProfilePlots(const ExperimentEvaluation& experiment,
                                    const ProfileEvaluation& profile);

}  // namespace rgbdbench::harness
