#include "harness/report/LongTermPlots.h"

#include <algorithm>
#include <cmath>

#include "harness/report/ReportedScore.h"
#include "harness/report/Table.h"

namespace rgbdbench::harness {

std::vector<Plot> BuildLongTermPlots(const ExperimentEvaluation& experiment,
                                     const ProfileEvaluation& profile,
                                     const std::string& category) {
    struct Entry {
        double f;
        PlotCurve precision_recall, f_score;
    };
    std::vector<Entry> entries;
    for (const VariantEvaluation& variant : profile.variants) {
        const metrics::Scores* scores = ScoresOf(variant, category);
        if (!scores) continue;
        const metrics::LongTermCurve& curve = scores->lt_curve;
        const std::optional<double> f = ReportedScore(variant, *scores, scores->lt_f);
        if (curve.f.empty() || !f) continue;
        const std::string label = LegendName(variant) + " [" + FormatFixed(*f, 3) + "]";
        Entry entry{*f, {label, {}, {}}, {label, {}, {}}};
        const double last = curve.f.size() > 1 ? static_cast<double>(curve.f.size() - 1) : 1.0;
        for (size_t i = 0; i < curve.f.size(); ++i) {
            if (std::isfinite(curve.recall[i]) && std::isfinite(curve.precision[i])) {
                entry.precision_recall.x.push_back(curve.recall[i]);
                entry.precision_recall.y.push_back(curve.precision[i]);
            }
            if (std::isfinite(curve.f[i])) {
                entry.f_score.x.push_back(static_cast<double>(i) / last);
                entry.f_score.y.push_back(curve.f[i]);
            }
        }
        entries.push_back(std::move(entry));
    }
    if (entries.empty()) return {};
    std::stable_sort(entries.begin(), entries.end(),
                     [](const Entry& a, const Entry& b) { return a.f > b.f; });

    const std::string where = category.empty() ? "overall" : category;
    std::string subtitle = "profile " + profile.profile.name;
    if (!experiment.ground_truth_note.empty()) {
        subtitle += "; ground truth = a reference tracker's output";
    }
    Plot precision_recall;
    precision_recall.id = FileSafe(profile.profile.name + "_pr_" + where);
    precision_recall.title = "Tracking precision-recall - " + where;
    precision_recall.x_label = "Tracking recall";
    precision_recall.y_label = "Tracking precision";
    Plot f_score;
    f_score.id = FileSafe(profile.profile.name + "_f_" + where);
    f_score.title = "Tracking F-score - " + where;
    f_score.x_label = "Normalized threshold (0 = highest confidence)";
    f_score.y_label = "F-score";
    for (Plot* plot : {&precision_recall, &f_score}) {
        plot->subtitle = subtitle;
        plot->category = category;
    }
    for (Entry& entry : entries) {
        precision_recall.curves.push_back(std::move(entry.precision_recall));
        f_score.curves.push_back(std::move(entry.f_score));
    }
    return {precision_recall, f_score};
}

}  // namespace rgbdbench::harness
