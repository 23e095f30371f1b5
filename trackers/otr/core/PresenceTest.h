// Target presence test (FuCoLoT's response ratio + CSR-rgbd++'s mask-area cue, as in OTR):
// q_t = R_t / mean(R over the last history_frames frames judged visible), and the ratio of the
// segmentation mask's area to the box area. The response cue fires when q_t < ratio_threshold,
// the area cue when the area ratio < area_ratio_threshold. With lost_needs_both_cues (the
// default, ALGORITHM.md's rule) the target is lost only when both fire; without it, when either
// fires (the paper's wording: present only if it "passes both tests").
#pragma once

#include <cstddef>
#include <deque>

namespace rgbdbench::otr {

struct PresenceOptions {
    int history_frames = 30;
    float ratio_threshold = 0.67f;
    float area_ratio_threshold = 0.11f;
    bool lost_needs_both_cues = true;
};

struct PresenceDecision {
    bool present = true;
    float q = 1.0f;  // R_t / mean; 1 while the history is empty
};

class PresenceTest {
public:
    explicit PresenceTest(PresenceOptions options = {}) : options_(options) {}

    void Reset() { history_.clear(); }
    // Decides on this frame's peak response and mask-area ratio; a "present" decision adds
    // peak to the history (a lost one does not: the mean is over visible frames only).
    PresenceDecision Decide(float peak, float area_ratio);
    float HistoryMean() const;
    std::size_t HistorySize() const { return history_.size(); }

private:
    PresenceOptions options_;
    std::deque<float> history_;
};

}  // namespace rgbdbench::otr
