#include "FrameVerdict.h"

namespace rgbdbench::otr {

FrameVerdict JudgeFrame(const FrameEvidence& evidence, const PresenceOptions& presence,
                        const FrameRules& rules) {
    FrameVerdict v;
    const float occluder = rules.use_occluder_cue ? evidence.occluder_ratio : 0.0f;
    v.hidden = occluder > rules.occluder_hidden_ratio;
    v.covered = occluder > rules.occluder_ratio_threshold;
    // A tracked box behind the target, under a rule that reads it.
    const bool tracked_behind = !evidence.was_lost && evidence.behind &&
                                rules.tracked_behind != FrameRules::kTrackedBehindIgnored;

    PresenceDecision cues = evidence.cues;
    if (!rules.use_presence_test) {
        cues.response_cue = cues.area_cue = false;
        v.present = true;
        v.rule = VerdictRule::kNoPresenceTest;
    } else {
        const bool behind =
            evidence.was_lost
                ? evidence.behind && rules.redetection_needs_target_depth
                : tracked_behind && rules.tracked_behind == FrameRules::kTrackedBehindLost;
        v.present = !behind && TargetPresent(cues, evidence.was_lost, v.hidden, presence);
        if (v.present) v.rule = evidence.was_lost ? VerdictRule::kFound : VerdictRule::kTracked;
        else if (behind) v.rule = VerdictRule::kBehind;
        else if (v.hidden) v.rule = VerdictRule::kHidden;
        else v.rule = evidence.was_lost ? VerdictRule::kStillLost : VerdictRule::kLostByCues;
        // A tracked target whose model no longer fits, answering weakly: lost.
        if (v.present && !evidence.was_lost && rules.lost_after_failed_fits > 0 &&
            cues.response_cue && evidence.failed_fits >= rules.lost_after_failed_fits &&
            (rules.lost_after_failed_fits_reach_mm <= 0 || evidence.out_of_reach)) {
            v.present = false;
            v.rule = VerdictRule::kLostByFailedFits;
        }
        // A lost target at its own depth, answering weakly: found again (a view it turned to),
        // when it is within the target's reach (the rule and a reach on).
        const bool within_reach = !RecoveryNeedsReach(rules) || !evidence.out_of_reach;
        if (!v.present && evidence.was_lost && rules.recovery_ratio_at_target_depth > 0 &&
            evidence.at_target_depth && !behind && !v.hidden && !v.covered && !cues.area_cue &&
            cues.q >= rules.recovery_ratio_at_target_depth) {
            v.present = within_reach;
            v.rule = within_reach ? VerdictRule::kFoundAtTargetDepth : VerdictRule::kOutOfReach;
        }
    }
    if (!v.present) return v;

    const bool doubtful = rules.freeze_learning_on_response_cue && cues.response_cue;
    const bool frozen =
        doubtful || v.covered || (rules.freeze_learning_on_area_cue && cues.area_cue);
    v.learn_filter = !frozen;
    v.learn_histograms = !(doubtful && rules.response_cue_freezes_histograms) && !v.covered;
    // (With "lost" and the presence test a tracked box behind is not present; without the
    // presence test it is present, and then at least not confident.)
    v.confident = !v.covered && !cues.response_cue && !cues.area_cue && !tracked_behind;
    return v;
}

}  // namespace rgbdbench::otr
