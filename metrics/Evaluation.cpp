#include "metrics/Evaluation.h"

#include <numeric>
#include <set>
#include <stdexcept>

#include "metrics/LongTermScores.h"
#include "metrics/Overlap.h"
#include "metrics/ThresholdCurve.h"
#include "metrics/VotToolkitLongTerm.h"

namespace rgbdbench::metrics {
namespace {

// What the scores of one sequence are built from, computed once per sequence.
//  - overlaps: PASCAL overlap of every scored frame (both-absent frames as the profile says).
//  - center_errors_px: frames whose ground truth has a box; +inf when the tracker has none.
//    Frames without a ground-truth box are left out of precision.
//  - counts for the PTB error types, over all scored frames.
struct SequenceFrames {
    std::vector<double> overlaps;
    std::vector<double> center_errors_px;
    int visible_count = 0, missed_count = 0;      // type I: visible, tracker reports absent
    int absent_count = 0, false_alarm_count = 0;  // type II: absent, tracker reports a box
    std::vector<LongTermFrame> long_term;
    VotToolkitSequence vot_toolkit;  // only under LongTermMethod::kVotToolkit

    void Append(const SequenceFrames& other) {
        overlaps.insert(overlaps.end(), other.overlaps.begin(), other.overlaps.end());
        center_errors_px.insert(center_errors_px.end(), other.center_errors_px.begin(),
                                other.center_errors_px.end());
        visible_count += other.visible_count;
        missed_count += other.missed_count;
        absent_count += other.absent_count;
        false_alarm_count += other.false_alarm_count;
    }
};

void ValidateSequences(const std::vector<TrackedSequence>& sequences) {
    std::set<std::string> names;
    for (const TrackedSequence& s : sequences) {
        const auto frames = std::to_string(s.ground_truth.size());
        if (s.prediction.size() != s.ground_truth.size()) {
            throw std::invalid_argument("sequence '" + s.name + "': prediction has " +
                                        std::to_string(s.prediction.size()) +
                                        " frames, ground truth " + frames);
        }
        if (!s.confidence.empty() && s.confidence.size() != s.ground_truth.size()) {
            throw std::invalid_argument("sequence '" + s.name + "': confidence has " +
                                        std::to_string(s.confidence.size()) +
                                        " values, ground truth " + frames + " frames");
        }
        if (!names.insert(s.name).second) {
            throw std::invalid_argument("sequence '" + s.name + "' is given twice");
        }
        // Out-of-range boxes would give infinite areas and NaN overlaps, i.e. silently wrong
        // averages and ranks: refuse them by frame.
        for (const auto* boxes : {&s.ground_truth, &s.prediction}) {
            for (size_t i = 0; i < boxes->size(); ++i) {
                const MaybeBox& box = (*boxes)[i];
                if (IsPresent(box) && !IsWithinRange(*box)) {
                    throw std::invalid_argument(
                        "sequence '" + s.name + "', frame " + std::to_string(i + 1) + ": the " +
                        (boxes == &s.ground_truth ? "ground-truth" : "predicted") +
                        " box has a coordinate beyond +-1e9 px, outside what can be scored");
                }
            }
        }
    }
}

SequenceFrames CollectFrames(const MetricProfile& profile, const TrackedSequence& sequence) {
    SequenceFrames frames;
    const PixelConvention convention = profile.pixel_convention;
    for (size_t i = profile.score_first_frame ? 0 : 1; i < sequence.ground_truth.size(); ++i) {
        const MaybeBox& truth = sequence.ground_truth[i];
        const MaybeBox& prediction = sequence.prediction[i];
        if (auto overlap = ComputePascalOverlap(truth, prediction, convention,
                                                profile.both_absent_counts_as_one)) {
            frames.overlaps.push_back(*overlap);
        }
        if (auto error = ComputeCenterError(truth, prediction, convention)) {
            frames.center_errors_px.push_back(*error);
        }
        const bool visible = IsPresent(truth);
        const bool reported = IsPresent(prediction);
        frames.visible_count += visible;
        frames.missed_count += visible && !reported;
        frames.absent_count += !visible;
        frames.false_alarm_count += !visible && reported;
    }
    if (profile.long_term == LongTermMethod::kVotToolkit) {
        frames.vot_toolkit = MakeVotToolkitSequence(sequence);
    } else {
        frames.long_term = MakeLongTermFrames(sequence, convention, profile.score_first_frame);
    }
    return frames;
}

double Ratio(int count, int total) { return total == 0 ? 0.0 : static_cast<double>(count) / total; }

// The frame-based scores of one group of frames (everything but the long-term scores).
Scores ScoreFrames(const MetricProfile& profile, const SequenceFrames& frames) {
    Scores scores;
    scores.frame_count = static_cast<int>(frames.overlaps.size());
    scores.success_curve =
        ComputeSuccessCurve(frames.overlaps, profile.success_thresholds, profile.success_strict);
    scores.auc = ComputeAreaUnderCurve(scores.success_curve);
    scores.success_rate = ComputeSuccessCurve(frames.overlaps, {profile.success_rate_threshold},
                                              profile.success_rate_strict)[0];
    scores.average_overlap = frames.overlaps.empty() ? 0.0
                                                     : std::accumulate(frames.overlaps.begin(),
                                                                       frames.overlaps.end(), 0.0) /
                                                           frames.overlaps.size();
    scores.precision_curve =
        ComputePrecisionCurve(frames.center_errors_px, profile.precision_thresholds_px);
    scores.precision =
        ComputePrecisionCurve(frames.center_errors_px, {profile.precision_score_threshold_px})[0];
    scores.type1_error_rate = Ratio(frames.missed_count, frames.visible_count);
    scores.type2_error_rate = Ratio(frames.false_alarm_count, frames.absent_count);
    return scores;
}

double Mean(const std::vector<Scores>& scores, double Scores::*field) {
    double sum = 0;
    for (const Scores& s : scores) sum += s.*field;
    return sum / scores.size();
}

std::vector<double> MeanCurve(const std::vector<Scores>& scores,
                              std::vector<double> Scores::*field) {
    std::vector<double> mean(scores.front().*field);
    for (size_t k = 1; k < scores.size(); ++k) {
        for (size_t i = 0; i < mean.size(); ++i) mean[i] += (scores[k].*field)[i];
    }
    for (double& x : mean) x /= scores.size();
    return mean;
}

// kPerSequence: each overlap score is the mean over the sequences that have scored frames, and
// precision the mean over the sequences with a visible target. Frame counts and the error-type
// rates stay pooled (a sequence where the target never leaves has no type II rate to average).
void AverageOverSequences(const MetricProfile& profile,
                          const std::vector<const SequenceFrames*>& group, Scores& scores) {
    std::vector<Scores> with_overlaps, with_center_errors;
    for (const SequenceFrames* frames : group) {
        const Scores s = ScoreFrames(profile, *frames);
        if (!frames->overlaps.empty()) with_overlaps.push_back(s);
        if (!frames->center_errors_px.empty()) with_center_errors.push_back(s);
    }
    if (!with_overlaps.empty()) {
        scores.success_curve = MeanCurve(with_overlaps, &Scores::success_curve);
        scores.auc = ComputeAreaUnderCurve(scores.success_curve);
        scores.success_rate = Mean(with_overlaps, &Scores::success_rate);
        scores.average_overlap = Mean(with_overlaps, &Scores::average_overlap);
    }
    if (!with_center_errors.empty()) {
        scores.precision_curve = MeanCurve(with_center_errors, &Scores::precision_curve);
        scores.precision = Mean(with_center_errors, &Scores::precision);
    }
}

// `vot_thresholds`: the VOT toolkit's thresholds over all sequences (kVotToolkit only).
Scores ScoreGroup(const MetricProfile& profile, const std::vector<const SequenceFrames*>& group,
                  const std::vector<double>& vot_thresholds) {
    SequenceFrames pooled;
    std::vector<std::vector<LongTermFrame>> long_term;
    std::vector<const VotToolkitSequence*> vot_toolkit;
    for (const SequenceFrames* frames : group) {
        pooled.Append(*frames);
        long_term.push_back(frames->long_term);
        vot_toolkit.push_back(&frames->vot_toolkit);
    }
    Scores scores = ScoreFrames(profile, pooled);
    if (profile.averaging == Averaging::kPerSequence) AverageOverSequences(profile, group, scores);
    scores.sequence_count = static_cast<int>(group.size());

    scores.lt_curve = profile.long_term == LongTermMethod::kVotToolkit
                          ? ComputeVotToolkitCurve(vot_toolkit, vot_thresholds)
                          : ComputeLongTermCurve(long_term, profile.averaging);
    const LongTermScores lt = ComputeLongTermScores(scores.lt_curve);
    scores.lt_precision = lt.precision;
    scores.lt_recall = lt.recall;
    scores.lt_f = lt.f;
    scores.lt_threshold = lt.threshold;
    return scores;
}

}  // namespace

TrackerEvaluation EvaluateTracker(const MetricProfile& profile,
                                  const std::vector<TrackedSequence>& sequences) {
    ValidateSequences(sequences);
    std::vector<SequenceFrames> frames;
    frames.reserve(sequences.size());
    for (const TrackedSequence& sequence : sequences) {
        frames.push_back(CollectFrames(profile, sequence));
    }

    std::vector<double> vot_thresholds;
    if (profile.long_term == LongTermMethod::kVotToolkit) {
        std::vector<VotToolkitSequence> all_toolkit;
        for (const SequenceFrames& f : frames) all_toolkit.push_back(f.vot_toolkit);
        vot_thresholds =
            DetermineVotToolkitThresholds(all_toolkit, profile.long_term_threshold_resolution);
    }

    TrackerEvaluation evaluation;
    std::vector<const SequenceFrames*> all;
    std::map<std::string, std::vector<const SequenceFrames*>> by_category;
    for (size_t i = 0; i < sequences.size(); ++i) {
        all.push_back(&frames[i]);
        const std::set<std::string> categories(sequences[i].categories.begin(),
                                               sequences[i].categories.end());
        for (const std::string& category : categories) {
            by_category[category].push_back(&frames[i]);
        }
        evaluation.per_sequence[sequences[i].name] =
            ScoreGroup(profile, {&frames[i]}, vot_thresholds);
    }
    evaluation.overall = ScoreGroup(profile, all, vot_thresholds);
    for (const auto& [category, group] : by_category) {
        evaluation.per_category[category] = ScoreGroup(profile, group, vot_thresholds);
    }
    return evaluation;
}

}  // namespace rgbdbench::metrics
