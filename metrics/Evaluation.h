// Scoring one tracker's results on a set of sequences under a metric profile.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "metrics/LongTermScores.h"
#include "metrics/MetricProfile.h"
#include "metrics/TrackedSequence.h"

namespace rgbdbench::metrics {

// All numbers one profile produces for one group of frames (a sequence, a category, or all).
struct Scores {
    int sequence_count = 0;
    int frame_count = 0;                  // frames scored
    std::vector<double> success_curve;    // one value per profile.success_thresholds
    double auc = 0;                       // mean of success_curve
    double success_rate = 0;              // success@threshold (PTB success, "success@0.5")
    double average_overlap = 0;           // mean per-frame PASCAL overlap
    std::vector<double> precision_curve;  // one value per profile.precision_thresholds_px
    double precision = 0;                 // at profile.precision_score_threshold_px
    // PTB error types: type I = target visible but tracker reports absent (missed target);
    // type II = target absent but tracker reports a box (false alarm). Rates over the frames
    // where the target is visible (type I) / absent (type II); 0 when there are none.
    double type1_error_rate = 0;
    double type2_error_rate = 0;
    // Long-term (VOT-LT): precision, recall and F at the confidence threshold maximising F.
    double lt_precision = 0;
    double lt_recall = 0;
    double lt_f = 0;
    double lt_threshold = 0;
    LongTermCurve lt_curve;  // the curve those are the best point of (precision-recall, F plots)
};

struct TrackerEvaluation {
    Scores overall;
    std::map<std::string, Scores> per_category;  // keyed by category / attribute name
    std::map<std::string, Scores> per_sequence;  // keyed by sequence name
};

// How frames enter the scores (frame 0 only when profile.score_first_frame):
//  - overlaps (success curve, auc, success_rate, average_overlap, frame_count): the PASCAL
//    overlap of every frame (Overlap.h); both-absent frames count 1 or are left out, as the
//    profile says. A box holding NaN is absent (Box.h IsPresent).
//  - precision: frames without a ground-truth box are left out; a visible target the tracker
//    reports absent is an infinite centre error (fails every threshold).
//  - kPerSequence averages each score over the sequences that have frames for it; frame_count
//    and the type I/II rates are always pooled over the group's frames.
//  - long-term scores: LongTermScores.h, with the profile's averaging; an empty confidence
//    vector means confidence 1 where the tracker reports a box and 0 where it does not. Under
//    LongTermMethod::kVotToolkit: VotToolkitLongTerm.h, with the thresholds determined once
//    from all sequences' confidences and used for every group (as the toolkit does), frame 0
//    always its initialisation frame; this throws std::invalid_argument for a sequence without
//    an image size.
// Scores every sequence, every category and all of them together. Throws std::invalid_argument
// (naming the sequence) if a sequence's vectors differ in length, if two sequences share a name,
// or if a reported box has a non-finite confidence. A sequence listing a category twice
// counts once in it.
TrackerEvaluation EvaluateTracker(const MetricProfile& profile,
                                  const std::vector<TrackedSequence>& sequences);

}  // namespace rgbdbench::metrics
