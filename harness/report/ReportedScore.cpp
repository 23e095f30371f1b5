#include "harness/report/ReportedScore.h"

#include <set>

namespace rgbdbench::harness {

bool AllJobsFailed(const VariantEvaluation& variant) {
    return variant.jobs_failed > 0 && variant.jobs_done == 0;
}

bool SomeJobsFailed(const VariantEvaluation& variant) {
    return variant.jobs_failed > 0 && variant.jobs_done > 0;
}

std::optional<double> ReportedScore(const VariantEvaluation& variant, const metrics::Scores& scores,
                                    double value) {
    if (AllJobsFailed(variant)) return std::nullopt;
    const bool missing = variant.published ? value == 0 : scores.frame_count == 0;
    if (missing) return std::nullopt;
    return value;
}

std::optional<double> ReportedFps(const VariantEvaluation& variant) {
    if (AllJobsFailed(variant) || !(variant.fps > 0)) return std::nullopt;
    return variant.fps;
}

std::vector<std::string> ReportedCategories(const ExperimentEvaluation& experiment,
                                            const ProfileEvaluation& profile) {
    std::vector<std::string> candidates = experiment.categories;
    if (candidates.empty()) {
        std::set<std::string> names;
        for (const auto& variant : profile.variants) {
            for (const auto& [name, scores] : variant.evaluation.per_category) names.insert(name);
        }
        candidates.assign(names.begin(), names.end());
    }
    std::vector<std::string> reported;
    for (const std::string& category : candidates) {
        for (const auto& variant : profile.variants) {
            const auto found = variant.evaluation.per_category.find(category);
            if (found != variant.evaluation.per_category.end() && !AllJobsFailed(variant) &&
                (variant.published || found->second.frame_count > 0)) {
                reported.push_back(category);
                break;
            }
        }
    }
    return reported;
}

}  // namespace rgbdbench::harness
