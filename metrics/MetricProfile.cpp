#include "metrics/MetricProfile.h"

#include <stdexcept>

namespace rgbdbench::metrics {
namespace {

// 0, 1/steps, ..., 1 (computed as i / steps, so that 0.15 is the double nearest 0.15).
std::vector<double> EvenThresholds(double last, int steps) {
    std::vector<double> thresholds;
    for (int i = 0; i <= steps; ++i) thresholds.push_back(last * i / steps);
    return thresholds;
}

// What every profile shares: 21 overlap thresholds 0, 0.05, ..., 1, precision at 0..50 px
// scored at 20 px, success@0.5, both-absent frames counting 1, frame 0 scored.
MetricProfile BaseProfile(std::string name, std::string description) {
    MetricProfile profile;
    profile.name = std::move(name);
    profile.description = std::move(description);
    profile.success_thresholds = EvenThresholds(1.0, 20);
    profile.precision_thresholds_px = EvenThresholds(50.0, 50);
    return profile;
}

// PTB's own evaluation defines only success@0.5 (IoU >= 0.5). The success curve uses IoU > t like
// the other profiles: with >= every failed frame (overlap 0) would pass at t = 0 and inflate
// the AUC by up to 1/21.
MetricProfile PtbProfile() {
    MetricProfile p = BaseProfile(
        "ptb", "PTB: continuous pixels, success@0.5 with IoU >= 0.5, both-absent frames = 1, "
               "frames pooled, type I/II error rates; success curve with IoU > t");
    p.success_strict = true;
    p.success_rate_strict = false;
    return p;
}

// Reproduces the OTR paper's STC table from the released results (docs/metrics.md; checked by
// tests/metrics/StcGoldenTest.cpp): IoU > t, frames pooled, frame 1 scored. The pixel convention
// does not change x,y,w,h results (Box.h); continuous is the STC toolkit's.
MetricProfile StcProfile() {
    MetricProfile p = BaseProfile(
        "stc", "STC: 21 thresholds with IoU > t, frames pooled over sequences, AUC = mean, "
               "precision at 20 px");
    p.success_strict = true;
    p.success_rate_strict = true;
    return p;
}

MetricProfile StcPerSequenceProfile() {
    MetricProfile p = StcProfile();
    p.name = "stc_per_sequence";
    p.description =
        "STC with per-sequence curves averaged: 21 thresholds with IoU > t, precision at 20 px";
    p.averaging = Averaging::kPerSequence;
    return p;
}

MetricProfile OtbProfile() {
    MetricProfile p = BaseProfile(
        "otb", "OTB MATLAB: inclusive pixels, 21 thresholds with IoU > t, per-sequence curves "
               "averaged, precision 0..50 px scored at 20 px");
    p.pixel_convention = PixelConvention::kInclusive;
    p.averaging = Averaging::kPerSequence;
    p.success_strict = true;
    p.success_rate_strict = true;
    return p;
}

MetricProfile VotLtProfile() {
    MetricProfile p = BaseProfile(
        "vot_lt", "VOT-LT: precision/recall/F at the confidence threshold maximising F, "
                  "per-sequence curves averaged; continuous pixels");
    p.averaging = Averaging::kPerSequence;
    p.success_strict = true;  // as ptb: a failed frame never passes at t = 0
    p.success_rate_strict = false;
    return p;
}

// vot_lt with the long-term scores computed exactly as the VOT toolkit's `vot analysis` does
// (docs/metrics.md lists the differences); the other scores are vot_lt's.
MetricProfile VotLtToolkitProfile() {
    MetricProfile p = VotLtProfile();
    p.name = "vot_lt_toolkit";
    p.description =
        "VOT toolkit long-term analysis: precision/recall/F at the best of at most 100 "
        "confidence thresholds, every frame with confidence >= tau selected, overlaps of "
        "rounded boxes bounded by the image, frame 1 the initialisation";
    p.long_term = LongTermMethod::kVotToolkit;
    return p;
}

}  // namespace

std::vector<std::string> MetricProfileNames() {
    return {"ptb", "stc", "stc_per_sequence", "otb", "vot_lt", "vot_lt_toolkit"};
}

bool ReportsLongTermScores(const MetricProfile& profile) {
    return profile.name == "vot_lt" || profile.name == "vot_lt_toolkit";
}

MetricProfile GetMetricProfile(const std::string& name) {
    if (name == "ptb") return PtbProfile();
    if (name == "stc") return StcProfile();
    if (name == "stc_per_sequence") return StcPerSequenceProfile();
    if (name == "otb") return OtbProfile();
    if (name == "vot_lt") return VotLtProfile();
    if (name == "vot_lt_toolkit") return VotLtToolkitProfile();
    std::string valid;
    for (const std::string& known : MetricProfileNames()) {
        valid += (valid.empty() ? "" : ", ") + known;
    }
    throw std::invalid_argument("unknown metric profile '" + name + "' (valid: " + valid + ")");
}

}  // namespace rgbdbench::metrics
