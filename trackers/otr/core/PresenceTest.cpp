#include "PresenceTest.h"

#include <numeric>

namespace rgbdbench::otr {

float PresenceTest::HistoryMean() const {
    if (history_.empty()) return 0.0f;
    return std::accumulate(history_.begin(), history_.end(), 0.0f) /
           static_cast<float>(history_.size());
}

PresenceDecision PresenceTest::Measure(float peak, float area_ratio) const {
    PresenceDecision d;
    float mean = HistoryMean();
    if (options_.history_includes_current && !history_.empty())
        mean = (mean * static_cast<float>(history_.size()) + peak) /
               static_cast<float>(history_.size() + 1);
    d.q = mean > 0 ? peak / mean : 1.0f;
    d.response_cue = d.q < options_.ratio_threshold;
    d.area_cue = area_ratio < options_.area_ratio_threshold;
    return d;
}

void PresenceTest::Rescale(float factor) {
    for (float& peak : history_) peak *= factor;
}

void PresenceTest::Remember(float peak) {
    history_.push_back(peak);
    while (static_cast<int>(history_.size()) > options_.history_frames) history_.pop_front();
}

bool TargetPresent(const PresenceDecision& cues, bool was_lost, bool hidden,
                   const PresenceOptions& options) {
    if (hidden) return false;
    if (was_lost) return !cues.response_cue && !(options.recovery_needs_both_cues && cues.area_cue);
    return options.lost_needs_both_cues ? !(cues.response_cue && cues.area_cue)
                                        : !(cues.response_cue || cues.area_cue);
}

PresenceDecision PresenceTest::Decide(float peak, float area_ratio, bool hidden) {
    PresenceDecision d = Measure(peak, area_ratio);
    d.present = TargetPresent(d, false, hidden, options_);
    if (d.present) Remember(peak);
    return d;
}

PresenceDecision PresenceTest::DecideRecovery(float peak, float area_ratio, bool hidden) {
    PresenceDecision d = Measure(peak, area_ratio);
    d.present = TargetPresent(d, true, hidden, options_);
    if (d.present) Remember(peak);
    return d;
}

}  // namespace rgbdbench::otr
