#include "PresenceTest.h"

#include <numeric>

namespace rgbdbench::otr {

float PresenceTest::HistoryMean() const {
    if (history_.empty()) return 0.0f;
    return std::accumulate(history_.begin(), history_.end(), 0.0f) /
           static_cast<float>(history_.size());
}

PresenceDecision PresenceTest::Decide(float peak, float area_ratio) {
    PresenceDecision d;
    const float mean = HistoryMean();
    d.q = mean > 0 ? peak / mean : 1.0f;
    const bool response_cue = d.q < options_.ratio_threshold;
    const bool area_cue = area_ratio < options_.area_ratio_threshold;
    d.present = options_.lost_needs_both_cues ? !(response_cue && area_cue)
                                              : !(response_cue || area_cue);
    if (d.present) {
        history_.push_back(peak);
        while (static_cast<int>(history_.size()) > options_.history_frames) history_.pop_front();
    }
    return d;
}

}  // namespace rgbdbench::otr
