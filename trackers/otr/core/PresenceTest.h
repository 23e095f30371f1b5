// Target presence test (FuCoLoT's response ratio + CSR-rgbd++'s mask-area cue, as in OTR):
// q_t = R_t / mean(R over the last history_frames frames judged visible; with
// history_includes_current, and R_t), and the ratio of the
// segmentation mask's area to the box area. The response cue fires when q_t < ratio_threshold,
// the area cue when the area ratio < area_ratio_threshold.
//
// A tracked target (Decide): with lost_needs_both_cues (the default, docs/otr.md's rule and
// the reference implementation's) it is lost only when both cues fire; without it, when either
// fires (the paper's wording: present only if it "passes both tests").
// A lost target (DecideRecovery): it is found again only when the response cue passes (the
// reference implementation's occlusion recovery), and with recovery_needs_both_cues (the
// default) the area cue too. The area cue alone never brings a target back: a search region
// holds many background patches whose colour and depth fill the box.
#pragma once

#include <cstddef>
#include <deque>

namespace rgbdbench::otr {

struct PresenceOptions {
    int history_frames = 30;
    float ratio_threshold = 0.67f;
    float area_ratio_threshold = 0.11f;
    bool lost_needs_both_cues = true;
    bool recovery_needs_both_cues = true;
    // The authors' q_t divides by a mean that already holds this frame's peak
    // (run_csr.m stores resp_score before analyze_mean_response); false: the mean of the earlier
    // visible frames only (ours). With a full history of n frames the two differ only by the
    // threshold: theirs fires below tau, ours below tau n / (n + 1 - tau).
    bool history_includes_current = false;
};

struct PresenceDecision {
    bool present = true;
    float q = 1.0f;             // R_t / mean; 1 while the history is empty
    bool response_cue = false;  // q < ratio_threshold
    bool area_cue = false;      // area ratio < area_ratio_threshold
};

// The rule above on measured cues: whether the target is present, for a tracked target
// (was_lost false) or a lost one.
bool TargetPresent(const PresenceDecision& cues, bool was_lost, bool hidden,
                   const PresenceOptions& options);

class PresenceTest {
public:
    explicit PresenceTest(PresenceOptions options = {}) : options_(options) {}

    void Reset() { history_.clear(); }
    // Decides for a tracked target on this frame's peak response and mask-area ratio; a
    // "present" decision adds peak to the history (a lost one does not: the mean is over
    // visible frames only).
    // hidden: another cue (the tracker's occluder cue) says that the target is out of sight;
    // the decision is then "lost" whatever the two cues say.
    PresenceDecision Decide(float peak, float area_ratio, bool hidden = false);
    // The same for a lost target, with the recovery rule above.
    PresenceDecision DecideRecovery(float peak, float area_ratio, bool hidden = false);
    // The two cues alone (q and which fired; present is not decided), without remembering.
    PresenceDecision Measure(float peak, float area_ratio) const;
    // Adds peak to the history (a frame the target was judged present in).
    void Remember(float peak);
    // Multiplies every remembered peak by factor (the filter they were measured with changed
    // to one whose typical peak is factor times as high).
    void Rescale(float factor);
    float HistoryMean() const;
    std::size_t HistorySize() const { return history_.size(); }

private:
    PresenceOptions options_;
    std::deque<float> history_;
};

}  // namespace rgbdbench::otr
