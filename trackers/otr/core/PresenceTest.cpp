#include "PresenceTest.h"

#include <numeric>

namespace rgbdbench::otr {

float PresenceTest::HistoryMean() const {
    if (history_.empty()) return 0.0f;
    return std::accumulate(history_.begin(), history_.end(), 0.0f) /
           static_cast<float>(history_.size());
}

PresenceDecision PresenceTest::Cues(float peak, float area_ratio) const {
    PresenceDecision d;
    const float mean = HistoryMean();
    d.q = mean > 0 ? peak / mean : 1.0f;
    d.response_cue = d.q < options_.ratio_threshold;
    d.area_cue = area_ratio < options_.area_ratio_threshold;
    return d;
}

void PresenceTest::Remember(float peak) {
    history_.push_back(peak);
    while (static_cast<int>(history_.size()) > options_.history_frames) history_.pop_front();
}

PresenceDecision PresenceTest::Decide(float peak, float area_ratio, bool hidden) {
    PresenceDecision d = Cues(peak, area_ratio);
    const bool visible = options_.lost_needs_both_cues ? !(d.response_cue && d.area_cue)
                                                       : !(d.response_cue || d.area_cue);
    d.present = visible && !hidden;
    if (d.present) Remember(peak);
    return d;
}

PresenceDecision PresenceTest::DecideRecovery(float peak, float area_ratio, bool hidden) {
    PresenceDecision d = Cues(peak, area_ratio);
    d.present = !hidden && !d.response_cue && !(options_.recovery_needs_both_cues && d.area_cue);
    if (d.present) Remember(peak);
    return d;
}

}  // namespace rgbdbench::otr
