// Named metric profiles: each benchmark's exact scoring protocol (docs/metrics.md).
// Every number the harness reports says which profile produced it.
#pragma once

#include <string>
#include <vector>

#include "metrics/Box.h"

namespace rgbdbench::metrics {

enum class Averaging {
    kFramesPooled,  // one curve over all frames of all sequences (STC table, GOT-10k)
    kPerSequence,   // one curve per sequence, then the mean of the curves (OTB, VOT-LT)
};

// How long-term precision, recall and F are computed.
enum class LongTermMethod {
    kRgbdbench,   // LongTermScores.h: every distinct confidence a threshold, reported frames only
    kVotToolkit,  // VotToolkitLongTerm.h: the VOT toolkit's analysis, bit for bit in its rules
};

struct MetricProfile {
    std::string name;
    std::string description;  // one line, printed under every table
    PixelConvention pixel_convention = PixelConvention::kContinuous;
    Averaging averaging = Averaging::kFramesPooled;
    // Success plot: thresholds on the overlap, and whether a frame passes with IoU > t (strict)
    // or IoU >= t.
    std::vector<double> success_thresholds;
    bool success_strict = true;
    // The single success number ("success@0.5"): fraction of frames with overlap >= (or >, when
    // success_rate_strict) success_rate_threshold.
    double success_rate_threshold = 0.5;
    bool success_rate_strict = false;
    // Precision plot: centre-error thresholds in pixels, and the one reported (20 px).
    std::vector<double> precision_thresholds_px;
    double precision_score_threshold_px = 20.0;
    // Overlap of a frame where neither ground truth nor tracker has a box: 1 (PTB) or the frame
    // is excluded (false).
    bool both_absent_counts_as_one = true;
    // Whether frame 0 (the initialisation frame) is scored.
    bool score_first_frame = true;
    // Long-term scores: our definition, or the VOT toolkit's with its threshold resolution
    // (the toolkit's default: 100, i.e. at most 98 confidences plus +-inf).
    LongTermMethod long_term = LongTermMethod::kRgbdbench;
    int long_term_threshold_resolution = 100;
};

// The profiles: "ptb", "stc", "stc_per_sequence", "otb", "vot_lt", "vot_lt_toolkit".
// Throws std::invalid_argument naming the valid profiles for an unknown name.
MetricProfile GetMetricProfile(const std::string& name);
// Whether reports show the long-term scores (LT Pr / Re / F, precision-recall and F plots):
// vot_lt and vot_lt_toolkit.
bool ReportsLongTermScores(const MetricProfile& profile);
std::vector<std::string> MetricProfileNames();

}  // namespace rgbdbench::metrics
