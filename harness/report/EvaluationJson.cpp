#include "harness/report/EvaluationJson.h"

#include <cmath>
#include <stdexcept>

#include "harness/report/ReportedScore.h"

namespace rgbdbench::harness {

namespace {

constexpr int kEvaluationSchemaVersion = 1;

nlohmann::json OrNull(const std::optional<double>& value) {
    return value ? nlohmann::json(*value) : nlohmann::json();
}

// `long_term`: the profile reports long-term scores (vot_lt, vot_lt_toolkit); their threshold
// may be +-inf (the toolkit's end points), written as null like any non-finite number.
nlohmann::json ScoresToJson(const VariantEvaluation& variant, const metrics::Scores& scores,
                            bool long_term) {
    auto reported = [&](double value) { return OrNull(ReportedScore(variant, scores, value)); };
    nlohmann::json json = {{"auc", reported(scores.auc)},
                           {"precision20", reported(scores.precision)},
                           {"success50", reported(scores.success_rate)},
                           {"average_overlap", reported(scores.average_overlap)}};
    if (long_term) {
        json["lt_precision"] = reported(scores.lt_precision);
        json["lt_recall"] = reported(scores.lt_recall);
        json["lt_f"] = reported(scores.lt_f);
        json["lt_threshold"] =
            std::isfinite(scores.lt_threshold) ? reported(scores.lt_threshold) : nlohmann::json();
    }
    return json;
}

}  // namespace

nlohmann::json ProfileToJson(const ProfileEvaluation& profile) {
    nlohmann::json trackers = nlohmann::json::object();
    for (const VariantEvaluation& variant : profile.variants) {
        // A paper's row may carry the name of one of ours (OTR beside our OTR).
        const std::string key =
            variant.published ? variant.variant + " (published)" : variant.variant;
        if (trackers.contains(key)) {
            throw std::invalid_argument("profile '" + profile.profile.name +
                                        "': two variants are named '" + key + "'");
        }
        const bool long_term = metrics::ReportsLongTermScores(profile.profile);
        nlohmann::json tracker = ScoresToJson(variant, variant.evaluation.overall, long_term);
        tracker["fps"] = OrNull(ReportedFps(variant));
        nlohmann::json per_category = nlohmann::json::object();
        for (const auto& [category, scores] : variant.evaluation.per_category) {
            per_category[category] = ScoresToJson(variant, scores, long_term);
        }
        tracker["per_category"] = std::move(per_category);
        if (!variant.per_dataset.empty() || !variant.failed_per_dataset.empty()) {
            nlohmann::json per_dataset = nlohmann::json::object();
            for (const auto& [dataset, scores] : variant.per_dataset) {
                per_dataset[dataset] = ScoresToJson(variant, scores, long_term);
                const auto failed = variant.failed_per_dataset.find(dataset);
                per_dataset[dataset]["failed_jobs"] =
                    failed == variant.failed_per_dataset.end() ? 0 : failed->second;
            }
            for (const auto& [dataset, failed] : variant.failed_per_dataset)
                if (!per_dataset.contains(dataset))
                    per_dataset[dataset] = {{"failed_jobs", failed}};
            tracker["per_dataset"] = std::move(per_dataset);
        }
        tracker["failed_jobs"] = variant.jobs_failed;
        tracker["published"] = variant.published;
        trackers[key] = std::move(tracker);
    }
    return {{"profile", profile.profile.name}, {"trackers", std::move(trackers)}};
}

nlohmann::json ExperimentToJson(const ExperimentEvaluation& experiment) {
    nlohmann::json profiles = nlohmann::json::array();
    for (const ProfileEvaluation& profile : experiment.profiles) {
        profiles.push_back(ProfileToJson(profile));
    }
    return {{"schema_version", kEvaluationSchemaVersion},
            {"experiment", experiment.name},
            {"dataset", experiment.dataset_description},
            {"ground_truth_note", experiment.ground_truth_note},
            {"notes", experiment.notes},
            {"profiles", std::move(profiles)}};
}

}  // namespace rgbdbench::harness
