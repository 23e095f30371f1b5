// Small literal evaluations for the report tests, built by hand (no metrics computation).
#pragma once

#include <string>
#include <vector>

#include "harness/eval/ExperimentEvaluation.h"

namespace rgbdbench::harness::report_test {

// A 3-threshold profile, enough to draw curves and check their lengths.
inline metrics::MetricProfile TestProfile(const std::string& name = "ptb") {
    metrics::MetricProfile profile;
    profile.name = name;
    profile.description = "test profile, IoU >= 0.5";
    profile.success_thresholds = {0.0, 0.5, 1.0};
    profile.precision_thresholds_px = {0.0, 10.0, 20.0};
    return profile;
}

inline metrics::Scores TestScores(double success_rate, double auc, double precision) {
    metrics::Scores scores;
    scores.sequence_count = 1;
    scores.frame_count = 100;
    scores.success_rate = success_rate;
    scores.average_overlap = success_rate - 0.1;
    scores.auc = auc;
    scores.success_curve = {1.0, auc, 0.0};
    scores.precision = precision;
    scores.precision_curve = {0.0, precision / 2, precision};
    scores.type1_error_rate = 0.1;
    scores.type2_error_rate = 0.2;
    return scores;
}

inline VariantEvaluation TestVariant(const std::string& name, double success_rate, double auc,
                                     double precision, double fps) {
    VariantEvaluation variant;
    variant.variant = name;
    variant.plugin = "test";
    variant.tracker_type = name;
    variant.fps = fps;
    variant.jobs_done = 2;
    variant.evaluation.overall = TestScores(success_rate, auc, precision);
    return variant;
}

// Two sequences (a: human, b: rigid), three variants: "otr_1" (best), "csr&co" (ties otr_1 on
// success@0.5 overall), and "broken", whose two jobs both failed.
inline ExperimentEvaluation SmallExperiment() {
    ExperimentEvaluation experiment;
    experiment.name = "small";
    experiment.dataset_description = "2 sequences";
    experiment.categories = {"human", "rigid"};

    VariantEvaluation otr = TestVariant("otr_1", 0.8, 0.6, 0.9, 25.0);
    otr.evaluation.per_category["human"] = TestScores(0.9, 0.7, 0.95);
    otr.evaluation.per_category["rigid"] = TestScores(0.5, 0.5, 0.85);
    otr.evaluation.per_sequence["a"] = TestScores(0.9, 0.7, 0.95);
    otr.evaluation.per_sequence["b"] = TestScores(0.5, 0.5, 0.85);

    VariantEvaluation csr = TestVariant("csr&co", 0.8, 0.5, 0.7, 5.25);
    csr.evaluation.per_category["human"] = TestScores(0.7, 0.6, 0.75);
    csr.evaluation.per_category["rigid"] = TestScores(0.6, 0.4, 0.65);
    csr.evaluation.per_sequence["a"] = TestScores(0.7, 0.6, 0.75);
    csr.evaluation.per_sequence["b"] = TestScores(0.6, 0.4, 0.65);

    VariantEvaluation broken;
    broken.variant = "broken";
    broken.jobs_failed = 2;
    broken.failed_sequences = {"a", "b"};

    experiment.profiles.push_back(ProfileEvaluation{TestProfile(), {otr, csr, broken}});
    return experiment;
}

}  // namespace rgbdbench::harness::report_test
