#include "metrics/VotToolkitLongTerm.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>

#include "metrics/VotToolkitOverlap.h"

namespace rgbdbench::metrics {

VotToolkitSequence MakeVotToolkitSequence(const TrackedSequence& sequence) {
    if (!sequence.image_size.Known()) {
        throw std::invalid_argument(
            "sequence '" + sequence.name +
            "': the vot_lt_toolkit profile bounds overlaps by the image, as the VOT toolkit does, "
            "but this sequence's image size is not known (score a run made by this version, or "
            "give the dataset folder as ground truth)");
    }
    VotToolkitSequence out;
    const size_t n = sequence.ground_truth.size();
    out.overlaps.reserve(n);
    out.confidences.reserve(n);
    for (size_t i = 0; i < n; ++i) {
        const MaybeBox& truth = sequence.ground_truth[i];
        const MaybeBox reported = i == 0 ? std::nullopt : sequence.prediction[i];
        out.visible_count += IsPresent(truth) ? 1 : 0;
        out.overlaps.push_back(ComputeVotToolkitOverlap(reported, truth, sequence.image_size));
        double confidence = 0;
        if (i > 0) {
            confidence = sequence.confidence.empty() ? (IsPresent(reported) ? 1.0 : 0.0)
                                                     : sequence.confidence[i];
        }
        out.confidences.push_back(confidence);
    }
    return out;
}

std::vector<double> DetermineVotToolkitThresholds(const std::vector<VotToolkitSequence>& sequences,
                                                  int resolution) {
    if (resolution < 3) throw std::invalid_argument("threshold resolution must be >= 3");
    std::vector<double> scores;
    for (const VotToolkitSequence& s : sequences)
        for (double c : s.confidences)
            if (!std::isnan(c)) scores.push_back(c);
    std::sort(scores.begin(), scores.end(), std::greater<>());

    std::vector<double> thresholds = {std::numeric_limits<double>::infinity()};
    const auto inner = static_cast<size_t>(resolution - 2);
    if (scores.size() > inner) {
        const auto n = static_cast<double>(scores.size());
        const double delta = std::floor(n / static_cast<double>(inner));
        // np.linspace(delta, n - delta, inner): start + i * step, the last one exactly stop.
        const double step = (n - 2 * delta) / static_cast<double>(inner - 1);
        for (size_t i = 0; i < inner; ++i) {
            const double position =
                i + 1 == inner ? n - delta : static_cast<double>(i) * step + delta;
            thresholds.push_back(scores[static_cast<size_t>(std::nearbyint(position))]);
        }
    } else {
        thresholds.insert(thresholds.end(), scores.begin(), scores.end());
    }
    thresholds.push_back(-std::numeric_limits<double>::infinity());
    return thresholds;
}

LongTermCurve ComputeVotToolkitCurve(const std::vector<const VotToolkitSequence*>& sequences,
                                     const std::vector<double>& thresholds) {
    LongTermCurve curve;
    curve.thresholds = thresholds;
    if (sequences.empty()) return curve;
    curve.precision.assign(thresholds.size(), 0.0);
    curve.recall.assign(thresholds.size(), 0.0);
    for (const VotToolkitSequence* s : sequences) {
        for (size_t t = 0; t < thresholds.size(); ++t) {
            double sum = 0;
            int selected = 0;
            for (size_t i = 0; i < s->overlaps.size(); ++i) {
                if (s->confidences[i] >= thresholds[t]) {
                    sum += s->overlaps[i];
                    ++selected;
                }
            }
            double precision = 1, recall = 0;
            if (selected > 0) {
                precision = sum / selected;
                // numpy's float division: x / 0 is inf (x > 0) or NaN (x = 0).
                recall = s->visible_count > 0 ? sum / s->visible_count
                         : sum > 0            ? std::numeric_limits<double>::infinity()
                                              : std::numeric_limits<double>::quiet_NaN();
            }
            curve.precision[t] += precision;
            curve.recall[t] += recall;
        }
    }
    const auto count = static_cast<double>(sequences.size());
    for (size_t t = 0; t < thresholds.size(); ++t) {
        curve.precision[t] /= count;
        curve.recall[t] /= count;
        const double pr = curve.precision[t], re = curve.recall[t];
        const double denominator = pr + re;
        curve.f.push_back(denominator == 0 ? std::numeric_limits<double>::quiet_NaN()
                                           : 2 * pr * re / denominator);
    }
    return curve;
}

}  // namespace rgbdbench::metrics
