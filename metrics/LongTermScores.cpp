#include "metrics/LongTermScores.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>
#include <stdexcept>

#include "metrics/Overlap.h"

namespace rgbdbench::metrics {
namespace {

// Reported frames of one sequence, sorted by confidence (highest first), with running overlap
// sums, so that Pr and Re at any threshold are one binary search away.
class SequenceCurve {
public:
    explicit SequenceCurve(const std::vector<LongTermFrame>& frames) {
        std::vector<LongTermFrame> reported;
        for (const LongTermFrame& frame : frames) {
            visible_count_ += frame.target_visible ? 1 : 0;
            if (frame.target_reported) reported.push_back(frame);
        }
        std::sort(reported.begin(), reported.end(),
                  [](const LongTermFrame& a, const LongTermFrame& b) {
                      return a.confidence > b.confidence;
                  });
        double sum = 0;
        for (const LongTermFrame& frame : reported) {
            confidences_.push_back(frame.confidence);
            overlap_sums_.push_back(sum += frame.overlap);
        }
    }

    // (Pr, Re) over the reported frames with confidence >= tau.
    std::pair<double, double> At(double tau) const {
        const auto selected = static_cast<size_t>(
            std::upper_bound(confidences_.begin(), confidences_.end(), tau, std::greater<>()) -
            confidences_.begin());
        const double sum = selected == 0 ? 0.0 : overlap_sums_[selected - 1];
        const double precision = selected == 0 ? 1.0 : sum / selected;
        const double recall = visible_count_ == 0 ? 0.0 : sum / visible_count_;
        return {precision, recall};
    }

    const std::vector<double>& confidences() const { return confidences_; }

private:
    std::vector<double> confidences_;  // descending
    std::vector<double> overlap_sums_;
    int visible_count_ = 0;
};

}  // namespace

std::vector<LongTermFrame> MakeLongTermFrames(const TrackedSequence& sequence,
                                              PixelConvention convention, bool score_first_frame) {
    std::vector<LongTermFrame> frames;
    for (size_t i = score_first_frame ? 0 : 1; i < sequence.ground_truth.size(); ++i) {
        LongTermFrame frame;
        frame.target_visible = IsPresent(sequence.ground_truth[i]);
        frame.target_reported = IsPresent(sequence.prediction[i]);
        if (frame.target_visible && frame.target_reported) {
            frame.overlap =
                ComputeIoU(*sequence.ground_truth[i], *sequence.prediction[i], convention);
        }
        frame.confidence = sequence.confidence.empty() ? (frame.target_reported ? 1.0 : 0.0)
                                                       : sequence.confidence[i];
        if (frame.target_reported && !std::isfinite(frame.confidence)) {
            throw std::invalid_argument("sequence '" + sequence.name + "', frame " +
                                        std::to_string(i) +
                                        ": a reported box needs a finite confidence");
        }
        frames.push_back(frame);
    }
    return frames;
}

LongTermCurve ComputeLongTermCurve(const std::vector<std::vector<LongTermFrame>>& sequences,
                                   Averaging averaging) {
    std::vector<SequenceCurve> curves;
    if (averaging == Averaging::kFramesPooled) {
        std::vector<LongTermFrame> pooled;
        for (const auto& frames : sequences)
            pooled.insert(pooled.end(), frames.begin(), frames.end());
        curves.emplace_back(pooled);
    } else {
        for (const auto& frames : sequences) curves.emplace_back(frames);
    }

    LongTermCurve curve;
    for (const SequenceCurve& c : curves) {
        curve.thresholds.insert(curve.thresholds.end(), c.confidences().begin(),
                                c.confidences().end());
    }
    std::sort(curve.thresholds.begin(), curve.thresholds.end(), std::greater<>());
    curve.thresholds.erase(std::unique(curve.thresholds.begin(), curve.thresholds.end()),
                           curve.thresholds.end());

    for (double tau : curve.thresholds) {
        double precision = 0, recall = 0;
        for (const SequenceCurve& c : curves) {
            const auto [pr, re] = c.At(tau);
            precision += pr / curves.size();
            recall += re / curves.size();
        }
        curve.precision.push_back(precision);
        curve.recall.push_back(recall);
        curve.f.push_back(precision + recall > 0 ? 2 * precision * recall / (precision + recall)
                                                 : 0.0);
    }
    return curve;
}

LongTermScores ComputeLongTermScores(const LongTermCurve& curve) {
    // The first largest F; NaN never wins (as Python's max() over a list whose first value is a
    // number, which is how the VOT toolkit picks it).
    std::optional<size_t> best;
    for (size_t i = 0; i < curve.f.size(); ++i)
        if (!std::isnan(curve.f[i]) && (!best || curve.f[i] > curve.f[*best])) best = i;
    if (!best) return {};
    return LongTermScores{curve.precision[*best], curve.recall[*best], curve.f[*best],
                          curve.thresholds[*best]};
}

}  // namespace rgbdbench::metrics
