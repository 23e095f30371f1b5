// Long-term tracking precision, recall and F exactly as the VOT toolkit computes them
// (vot/analysis/longterm.py: determine_thresholds, compute_tpr_curves, PrecisionRecallCurve,
// FScoreCurve, PrecisionRecall), for the `vot_lt_toolkit` profile. docs/metrics.md lists where
// this differs from our own `vot_lt` (LongTermScores.h).
#pragma once

#include <vector>

#include "metrics/LongTermScores.h"
#include "metrics/TrackedSequence.h"

namespace rgbdbench::metrics {

// One sequence as compute_tpr_curves sees it: one entry per frame, frame 0 included.
struct VotToolkitSequence {
    // ComputeVotToolkitOverlap(prediction, ground truth, image) per frame. Frame 0 is the
    // toolkit's initialisation code (an empty region), whatever the tracker reported there.
    std::vector<double> overlaps;
    // Per frame; frame 0 has 0 (the toolkit's default for a frame without a confidence). A NaN
    // confidence is never selected and is not a threshold.
    std::vector<double> confidences;
    // Frames whose ground truth is a region (not absent), frame 0 included.
    int visible_count = 0;
};

// The frames of `sequence`. Without confidences, a reported box has confidence 1 and an absent
// one 0 (as in LongTermScores.h). Throws std::invalid_argument naming the sequence when its
// image size is unknown, since the toolkit bounds every overlap by the image.
VotToolkitSequence MakeVotToolkitSequence(const TrackedSequence& sequence);

// determine_thresholds: every confidence of every sequence (NaN left out), sorted descending;
// when there are more than resolution - 2, the resolution - 2 values at the indices
// round(linspace(d, n - d, resolution - 2)) with d = floor(n / (resolution - 2)) (round half
// to even); then +inf first and -inf last. Duplicates are kept. Requires resolution >= 3.
std::vector<double> DetermineVotToolkitThresholds(const std::vector<VotToolkitSequence>& sequences,
                                                  int resolution);

// At each threshold tau (the same thresholds for every sequence), per sequence: the selected
// frames are all frames with confidence >= tau, whether the tracker reported a box there or
// not; Pr = their mean overlap and Re = their overlap sum / visible_count, or Pr = 1, Re = 0
// when none is selected. Pr and Re are summed over the sequences in order and divided by their
// number; F = 2 Pr Re / (Pr + Re) with IEEE arithmetic (a sequence without a visible frame
// gives Re = inf or NaN, and F = NaN, as in the toolkit).
LongTermCurve ComputeVotToolkitCurve(const std::vector<const VotToolkitSequence*>& sequences,
                                     const std::vector<double>& thresholds);

}  // namespace rgbdbench::metrics
