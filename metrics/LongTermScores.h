// Long-term tracking precision, recall and F-score over confidence thresholds (VOT-LT,
// docs/metrics.md "Long-term"), following the VOT toolkit's definition.
#pragma once

#include <vector>

#include "metrics/MetricProfile.h"
#include "metrics/TrackedSequence.h"

namespace rgbdbench::metrics {

// One frame as the long-term measures see it.
struct LongTermFrame {
    bool target_visible = false;   // the ground truth has a box
    bool target_reported = false;  // the tracker reports a box
    double overlap = 0;            // IoU when both have a box, else 0
    double confidence = 0;         // the tracker's confidence that the target is there
};

// The frames of `sequence` (frame 0 left out unless score_first_frame). When the sequence has
// no confidences, a reported box has confidence 1 and an absent one 0. Throws
// std::invalid_argument (naming sequence and frame) for a reported box with a non-finite
// confidence. Expects ground_truth, prediction and (if not empty) confidence of equal length.
std::vector<LongTermFrame> MakeLongTermFrames(const TrackedSequence& sequence,
                                              PixelConvention convention, bool score_first_frame);

// Pr, Re and F at each threshold tau. The thresholds are the distinct confidences of reported
// frames, highest first. At tau, the selected frames are the reported frames with confidence
// >= tau; Pr = their mean overlap (1 when none is selected, as the VOT toolkit),
// Re = their overlap sum / number of frames with the target visible (0 when there are none).
// kPerSequence averages Pr and Re over sequences at each tau (then F from the averages);
// kFramesPooled treats all frames as one sequence.
struct LongTermCurve {
    std::vector<double> thresholds;
    std::vector<double> precision;
    std::vector<double> recall;
    std::vector<double> f;
};
LongTermCurve ComputeLongTermCurve(const std::vector<std::vector<LongTermFrame>>& sequences,
                                   Averaging averaging);

// The point of the curve with the largest F (the highest tau among equal F; NaN values of F are
// passed over). All zeros for an empty curve (no frame reported the target).
struct LongTermScores {
    double precision = 0;
    double recall = 0;
    double f = 0;
    double threshold = 0;
};
LongTermScores ComputeLongTermScores(const LongTermCurve& curve);

}  // namespace rgbdbench::metrics
