#include "harness/report/Plot.h"

#include <algorithm>
#include <cctype>
#include <set>
#include <stdexcept>

#include "harness/report/LongTermPlots.h"
#include "harness/report/ReportedScore.h"
#include "harness/report/Table.h"

namespace rgbdbench::harness {

const metrics::Scores* ScoresOf(const VariantEvaluation& variant, const std::string& category) {
    if (category.empty()) return &variant.evaluation.overall;
    const auto found = variant.evaluation.per_category.find(category);
    return found == variant.evaluation.per_category.end() ? nullptr : &found->second;
}

std::string LegendName(const VariantEvaluation& variant) {
    std::string name = variant.variant;
    if (variant.published) name += " (paper)";
    if (SomeJobsFailed(variant)) name += " (incomplete)";
    return name;
}

std::string FileSafe(const std::string& text) {
    std::string safe;
    for (char c : text) {
        const bool keep = std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_';
        safe += keep ? c : '_';
    }
    return safe;
}

namespace {

struct CurveSource {
    std::string kind;                       // "success" / "precision"
    const std::vector<double>* thresholds;  // the profile's x values
    const std::vector<double>& (*curve)(const metrics::Scores&);
    double (*score)(const metrics::Scores&);  // the legend number
};

// file_stem: the category's part of the plot's file name (unique among the profile's plots).
std::optional<Plot> BuildCurvePlot(const ExperimentEvaluation& experiment,
                                   const ProfileEvaluation& profile, const std::string& category,
                                   const std::string& file_stem, const CurveSource& source) {
    const std::vector<double>& thresholds = *source.thresholds;
    if (thresholds.empty()) return std::nullopt;
    struct Entry {
        double score;
        PlotCurve curve;
    };
    std::vector<Entry> entries;
    for (const VariantEvaluation& variant : profile.variants) {
        const metrics::Scores* scores = ScoresOf(variant, category);
        if (!scores) continue;
        const std::vector<double>& values = source.curve(*scores);
        const std::optional<double> score = ReportedScore(variant, *scores, source.score(*scores));
        if (values.empty() || !score) continue;
        if (values.size() != thresholds.size()) {
            throw std::invalid_argument("variant '" + variant.variant + "', profile '" +
                                        profile.profile.name + "': " + source.kind + " curve has " +
                                        std::to_string(values.size()) + " values for " +
                                        std::to_string(thresholds.size()) + " thresholds");
        }
        entries.push_back(
            {*score, PlotCurve{LegendName(variant) + " [" + FormatFixed(*score, 3) + "]",
                               thresholds, values}});
    }
    if (entries.empty()) return std::nullopt;
    std::stable_sort(entries.begin(), entries.end(),
                     [](const Entry& a, const Entry& b) { return a.score > b.score; });

    Plot plot;
    const std::string where = category.empty() ? "overall" : category;
    plot.id = FileSafe(profile.profile.name + "_" + source.kind + "_") + file_stem;
    plot.category = category;
    plot.subtitle = "profile " + profile.profile.name;
    if (!experiment.ground_truth_note.empty()) {
        plot.subtitle += "; ground truth = a reference tracker's output";
    }
    plot.x_min = std::min(0.0, *std::min_element(thresholds.begin(), thresholds.end()));
    plot.x_max = *std::max_element(thresholds.begin(), thresholds.end());
    // A sweep of thousands of variants would draw thousands of curves and legend rows (a PNG
    // of tens of MB that no one can read): the best kMaxPlotCurves are drawn, and the subtitle
    // says so; the tables list every variant.
    if (entries.size() > kMaxPlotCurves) {
        plot.subtitle += "; the " + std::to_string(kMaxPlotCurves) + " best of " +
                         std::to_string(entries.size()) + " variants";
        entries.resize(kMaxPlotCurves);
    }
    for (Entry& entry : entries) plot.curves.push_back(std::move(entry.curve));
    if (source.kind == "success") {
        plot.title = "Success plot - " + where;
        plot.x_label = "Overlap threshold";
        plot.y_label = "Success rate";
    } else {
        plot.title = "Precision plot - " + where;
        plot.x_label = "Location error threshold [px]";
        plot.y_label = "Precision";
    }
    return plot;
}

CurveSource SuccessSource(const ProfileEvaluation& profile) {
    return {"success", &profile.profile.success_thresholds,
            [](const metrics::Scores& s) -> const std::vector<double>& { return s.success_curve; },
            [](const metrics::Scores& s) { return s.auc; }};
}

CurveSource PrecisionSource(const ProfileEvaluation& profile) {
    return {
        "precision", &profile.profile.precision_thresholds_px,
        [](const metrics::Scores& s) -> const std::vector<double>& { return s.precision_curve; },
        [](const metrics::Scores& s) { return s.precision; }};
}

std::string CategoryStem(const std::string& category) {
    return FileSafe(category.empty() ? "overall" : category);
}

}  // namespace

std::optional<Plot> BuildSuccessPlot(const ExperimentEvaluation& experiment,
                                     const ProfileEvaluation& profile,
                                     const std::string& category) {
    return BuildCurvePlot(experiment, profile, category, CategoryStem(category),
                          SuccessSource(profile));
}

std::optional<Plot> BuildPrecisionPlot(const ExperimentEvaluation& experiment,
                                       const ProfileEvaluation& profile,
                                       const std::string& category) {
    return BuildCurvePlot(experiment, profile, category, CategoryStem(category),
                          PrecisionSource(profile));
}

std::vector<Plot> BuildProfilePlots(const ExperimentEvaluation& experiment,
                                    const ProfileEvaluation& profile) {
    std::vector<std::string> groups = {""};
    for (const std::string& category : ReportedCategories(experiment, profile)) {
        groups.push_back(category);
    }
    // Names that differ only in characters a file name cannot hold ("a/b", "a b", "a_b") get
    // one stem each: the first keeps it, the others are numbered, so no plot overwrites another.
    std::set<std::string> stems;
    std::vector<Plot> plots;
    for (const std::string& group : groups) {
        std::string stem = CategoryStem(group);
        for (int n = 2; !stems.insert(stem).second; ++n)
            stem = CategoryStem(group) + "-" + std::to_string(n);
        if (auto plot = BuildCurvePlot(experiment, profile, group, stem, SuccessSource(profile))) {
            plots.push_back(std::move(*plot));
        }
        if (auto plot =
                BuildCurvePlot(experiment, profile, group, stem, PrecisionSource(profile))) {
            plots.push_back(std::move(*plot));
        }
        if (metrics::ReportsLongTermScores(profile.profile)) {
            for (auto& plot : BuildLongTermPlots(experiment, profile, group))
                plots.push_back(std::move(plot));
        }
    }
    return plots;
}

}  // namespace rgbdbench::harness
