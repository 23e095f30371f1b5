// The frame's verdict on given cues: every rule of FrameVerdict.h, one case each.
#include "FrameVerdict.h"

#include <gtest/gtest.h>

namespace rgbdbench::otr {
namespace {

FrameEvidence Cues(bool response_cue, bool area_cue, float occluder = 0, bool was_lost = false) {
    FrameEvidence e;
    e.was_lost = was_lost;
    e.cues.response_cue = response_cue;
    e.cues.area_cue = area_cue;
    e.occluder_ratio = occluder;
    return e;
}

FrameVerdict Judge(const FrameEvidence& e, const FrameRules& rules = {},
                   const PresenceOptions& presence = {}) {
    return JudgeFrame(e, presence, rules);
}

TEST(FrameVerdict, ACleanFrameLearnsEverythingAndMayKeepTheView) {
    const FrameVerdict v = Judge(Cues(false, false));
    EXPECT_TRUE(v.present);
    EXPECT_TRUE(v.learn_filter);
    EXPECT_TRUE(v.learn_histograms);
    EXPECT_TRUE(v.confident);
    EXPECT_FALSE(v.hidden);
    EXPECT_FALSE(v.covered);
}

TEST(FrameVerdict, ATrackedTargetIsLostWhenBothCuesFireAndThenNothingLearns) {
    const FrameVerdict v = Judge(Cues(true, true));
    EXPECT_FALSE(v.present);
    EXPECT_FALSE(v.learn_filter);
    EXPECT_FALSE(v.learn_histograms);
    EXPECT_FALSE(v.confident);
    // Either cue alone loses it under the paper's wording.
    PresenceOptions either;
    either.lost_needs_both_cues = false;
    EXPECT_FALSE(Judge(Cues(true, false), {}, either).present);
    EXPECT_FALSE(Judge(Cues(false, true), {}, either).present);
    EXPECT_TRUE(Judge(Cues(false, false), {}, either).present);
}

TEST(FrameVerdict, TheAreaCueFreezesTheFilterButNotTheHistograms) {
    const FrameVerdict v = Judge(Cues(false, true));
    EXPECT_TRUE(v.present);
    EXPECT_FALSE(v.learn_filter);
    EXPECT_TRUE(v.learn_histograms);
    EXPECT_FALSE(v.confident);
    FrameRules no_freeze;
    no_freeze.freeze_learning_on_area_cue = false;
    EXPECT_TRUE(Judge(Cues(false, true), no_freeze).learn_filter);
}

TEST(FrameVerdict, TheResponseCueFreezesEverythingOnlyWhenAskedTo) {
    const FrameVerdict lenient = Judge(Cues(true, false));
    EXPECT_TRUE(lenient.present);
    EXPECT_TRUE(lenient.learn_filter);
    EXPECT_TRUE(lenient.learn_histograms);
    EXPECT_FALSE(lenient.confident) << "a doubtful response keeps no view, takes no depth";
    FrameRules strict;
    strict.freeze_learning_on_response_cue = true;
    const FrameVerdict v = Judge(Cues(true, false), strict);
    EXPECT_TRUE(v.present);
    EXPECT_FALSE(v.learn_filter);
    EXPECT_FALSE(v.learn_histograms);
    EXPECT_FALSE(v.confident);
    // Freezing what the area cue freezes: the filter only, the histograms go on learning.
    strict.response_cue_freezes_histograms = false;
    const FrameVerdict filter_only = Judge(Cues(true, false), strict);
    EXPECT_TRUE(filter_only.present);
    EXPECT_FALSE(filter_only.learn_filter);
    EXPECT_TRUE(filter_only.learn_histograms);
    EXPECT_FALSE(filter_only.confident);
    const FrameVerdict clean = Judge(Cues(false, false), strict);
    EXPECT_TRUE(clean.learn_filter && clean.learn_histograms) << "no cue: everything learns";
    const FrameVerdict covered = Judge(Cues(true, false, 0.4f), strict);
    EXPECT_TRUE(covered.present);
    EXPECT_FALSE(covered.learn_histograms) << "a covered box still learns nothing";
}

TEST(FrameVerdict, ACoveredBoxLearnsNothingAndAHiddenTargetIsAbsent) {
    const FrameVerdict covered = Judge(Cues(false, false, 0.4f));
    EXPECT_TRUE(covered.covered);
    EXPECT_FALSE(covered.hidden);
    EXPECT_TRUE(covered.present);
    EXPECT_FALSE(covered.learn_filter);
    EXPECT_FALSE(covered.learn_histograms);
    EXPECT_FALSE(covered.confident);
    const FrameVerdict hidden = Judge(Cues(false, false, 0.6f));
    EXPECT_TRUE(hidden.hidden);
    EXPECT_FALSE(hidden.present) << "hidden whatever the presence cues say";
    EXPECT_FALSE(Judge(Cues(false, false, 0.6f, true)).present) << "and not found again there";
    // Exactly at a threshold is not above it.
    EXPECT_FALSE(Judge(Cues(false, false, 0.3f)).covered);
    FrameRules never_hide;
    never_hide.occluder_hidden_ratio = 1;
    EXPECT_TRUE(Judge(Cues(false, false, 1.0f), never_hide).present);
    FrameRules no_cue;
    no_cue.use_occluder_cue = false;
    const FrameVerdict ignored = Judge(Cues(false, false, 0.9f), no_cue);
    EXPECT_TRUE(ignored.present);
    EXPECT_TRUE(ignored.learn_filter);
    EXPECT_FALSE(ignored.covered);
}

TEST(FrameVerdict, ALostTargetNeedsItsResponseBackAndTheAreaCueAloneNeverRecoversIt) {
    EXPECT_FALSE(Judge(Cues(true, false, 0, true)).present) << "background filling the box";
    EXPECT_FALSE(Judge(Cues(false, true, 0, true)).present) << "both cues must pass";
    EXPECT_TRUE(Judge(Cues(false, false, 0, true)).present);
    PresenceOptions reference;  // the reference code's recovery: the response cue alone
    reference.recovery_needs_both_cues = false;
    EXPECT_TRUE(Judge(Cues(false, true, 0, true), {}, reference).present);
    EXPECT_FALSE(Judge(Cues(true, false, 0, true), {}, reference).present);
    // A tracked target with one cue firing is still present: the two rules differ.
    EXPECT_TRUE(Judge(Cues(true, false)).present);
}

TEST(FrameVerdict, WithTheDepthGateALostTargetIsNotFoundBehindItself) {
    FrameEvidence behind = Cues(false, false, 0, true);  // both cues pass: found again
    behind.behind = true;
    const FrameRules gate;  // the default
    ASSERT_TRUE(gate.redetection_needs_target_depth);
    FrameRules off;
    off.redetection_needs_target_depth = false;
    EXPECT_TRUE(Judge(behind, off).present) << "off: the depth is not read";
    const FrameVerdict v = Judge(behind, gate);
    EXPECT_FALSE(v.present);
    EXPECT_FALSE(v.learn_filter);
    EXPECT_FALSE(v.learn_histograms);
    EXPECT_FALSE(v.confident);
    // Only a re-detection is gated: a tracked target stays present.
    FrameEvidence tracked = behind;
    tracked.was_lost = false;
    EXPECT_TRUE(Judge(tracked, gate).present);
    // Not behind: the presence cues decide as before.
    FrameEvidence there = Cues(false, false, 0, true);
    EXPECT_TRUE(Judge(there, gate).present);
    EXPECT_FALSE(Judge(Cues(true, false, 0, true), gate).present);
}

TEST(FrameVerdict, ALostTargetAtItsOwnDepthIsFoundAgainWithAWeakerResponse) {
    // A re-detection at the target's depth, q 0.5: below presence_ratio_threshold (0.67).
    FrameEvidence weak = Cues(true, false, 0, true);
    weak.cues.q = 0.5f;
    weak.at_target_depth = true;
    FrameRules off;
    off.recovery_ratio_at_target_depth = 0;
    EXPECT_FALSE(Judge(weak, off).present) << "off: the response alone decides";
    const FrameRules rule;  // the default
    ASSERT_EQ(rule.recovery_ratio_at_target_depth, 0.45f);
    const FrameVerdict v = Judge(weak, rule);
    EXPECT_TRUE(v.present);
    EXPECT_TRUE(v.learn_filter) << "it learns the view it is found in";
    EXPECT_TRUE(v.learn_histograms);
    EXPECT_FALSE(v.confident) << "a fired response cue: no snapshot, no new reference depth";
    // Every other condition is needed.
    FrameEvidence weaker = weak;
    weaker.cues.q = 0.44f;
    EXPECT_FALSE(Judge(weaker, rule).present) << "q below the rule's ratio";
    FrameEvidence at_ratio = weak;
    at_ratio.cues.q = 0.45f;
    EXPECT_TRUE(Judge(at_ratio, rule).present) << "q at the ratio is enough";
    FrameEvidence elsewhere = weak;
    elsewhere.at_target_depth = false;
    EXPECT_FALSE(Judge(elsewhere, rule).present) << "not at the target's depth";
    FrameEvidence empty = weak;
    empty.cues.area_cue = true;
    EXPECT_FALSE(Judge(empty, rule).present) << "the area cue fired";
    FrameEvidence covered = weak;
    covered.occluder_ratio = 0.35f;
    EXPECT_FALSE(Judge(covered, rule).present) << "covered";
    FrameEvidence behind = weak;
    behind.behind = true;
    EXPECT_FALSE(Judge(behind, rule).present) << "behind the target (the depth gate)";
    // It is a recovery rule: a tracked target is judged as before. Under the paper's wording
    // (lost when either cue fires) a tracked target with the response cue fired is lost, and
    // the rule, whose every other condition holds, does not keep it.
    FrameEvidence tracked = weak;
    tracked.was_lost = false;
    PresenceOptions either;
    either.lost_needs_both_cues = false;
    EXPECT_FALSE(Judge(tracked, rule, either).present);
}

TEST(FrameVerdict, ATrackedTargetWhoseModelNoLongerFitsIsLostOnAWeakResponse) {
    // Tracked, the response cue fired, the area cue passing: present by the cues alone.
    FrameEvidence weak = Cues(true, false);
    weak.failed_fits = 3;
    FrameRules off;
    off.lost_after_failed_fits = 0;
    EXPECT_TRUE(Judge(weak, off).present) << "off: the two cues alone decide";
    EXPECT_EQ(FrameRules{}.lost_after_failed_fits, 1) << "on by default, with depth's word";
    EXPECT_GT(FrameRules{}.lost_after_failed_fits_reach_mm, 0) << "at any depth it loses bag1";
    FrameRules rule;
    rule.lost_after_failed_fits = 1;           // the last frame's fit failed
    rule.lost_after_failed_fits_reach_mm = 0;  // at any depth
    weak.failed_fits = 1;
    EXPECT_FALSE(Judge(weak, rule).present);
    weak.failed_fits = 3;
    rule.lost_after_failed_fits = 3;
    const FrameVerdict v = Judge(weak, rule);
    EXPECT_FALSE(v.present) << "the model is the second witness, beside the area cue";
    EXPECT_FALSE(v.learn_filter);
    EXPECT_FALSE(v.learn_histograms);
    EXPECT_FALSE(v.confident);
    // Each condition is needed.
    FrameEvidence fewer = weak;
    fewer.failed_fits = 2;
    EXPECT_TRUE(Judge(fewer, rule).present) << "fewer failed fits in a row than the rule's";
    FrameEvidence strong = weak;
    strong.cues.response_cue = false;
    EXPECT_TRUE(Judge(strong, rule).present) << "the response cue did not fire";
    EXPECT_TRUE(Judge(strong, rule).confident);
    // A lost target is judged by the recovery rules, whatever the model's failures (it is not
    // fitted while lost): found again at its own depth on a weak response.
    FrameEvidence found = Cues(true, false, 0, true);
    found.cues.q = 0.5f;
    found.at_target_depth = true;
    found.failed_fits = 10;
    EXPECT_TRUE(Judge(found, rule).present);
}

TEST(FrameVerdict, WithADepthToleranceTheFailedFitRuleNeedsTheBoxOutOfTheTargetsReach) {
    FrameEvidence weak = Cues(true, false);  // tracked, the response cue fired
    weak.failed_fits = 1;
    FrameRules rule;
    rule.lost_after_failed_fits = 1;
    rule.lost_after_failed_fits_reach_mm = 60;
    weak.out_of_reach = false;
    EXPECT_TRUE(Judge(weak, rule).present) << "within reach: the fit's failure alone is not enough";
    weak.out_of_reach = true;
    EXPECT_FALSE(Judge(weak, rule).present) << "a surface nearer or farther than the target";
    FrameEvidence strong = weak;
    strong.cues.response_cue = false;
    EXPECT_TRUE(Judge(strong, rule).present) << "out of reach alone does not lose it";
    FrameEvidence fitted = weak;
    fitted.failed_fits = 0;
    EXPECT_TRUE(Judge(fitted, rule).present) << "nor with a fit that passed";
    rule.lost_after_failed_fits = 0;
    EXPECT_TRUE(Judge(weak, rule).present) << "the tolerance refines the rule, off without it";
    rule.lost_after_failed_fits = 1;
    rule.lost_after_failed_fits_reach_mm = 0;
    weak.out_of_reach = false;
    EXPECT_FALSE(Judge(weak, rule).present) << "tolerance 0: at any depth";
}

TEST(FrameVerdict, TheRecoveryAtTheTargetsDepthNeedsThePlaceWithinTheTargetsReach) {
    // A re-detection at the target's depth on a weak response (q 0.5, below 0.67), but out of
    // the reach of the depth the target was followed to: a lookalike standing just in front.
    FrameEvidence lookalike = Cues(true, false, 0, true);
    lookalike.cues.q = 0.5f;
    lookalike.at_target_depth = true;
    lookalike.out_of_reach = true;
    const FrameRules rule;  // the default
    ASSERT_TRUE(rule.recovery_at_target_depth_needs_reach);
    ASSERT_GT(rule.lost_after_failed_fits_reach_mm, 0);
    EXPECT_FALSE(Judge(lookalike, rule).present) << "at the reference's depth, not the target's";
    FrameEvidence target = lookalike;
    target.out_of_reach = false;
    EXPECT_TRUE(Judge(target, rule).present) << "within reach: found again";
    FrameRules off = rule;
    off.recovery_at_target_depth_needs_reach = false;
    EXPECT_TRUE(Judge(lookalike, off).present) << "off: the base margin alone";
    FrameRules no_reach = rule;
    no_reach.lost_after_failed_fits_reach_mm = 0;
    EXPECT_TRUE(Judge(lookalike, no_reach).present) << "no reach, nothing to be out of";
    // Only the weak-response recovery asks: a strong response (q above the presence ratio)
    // is found again by the presence test itself, out of reach or not.
    FrameEvidence strong = lookalike;
    strong.cues.response_cue = false;
    strong.cues.q = 0.9f;
    EXPECT_TRUE(Judge(strong, rule).present);
    EXPECT_EQ(Judge(strong, rule).rule, VerdictRule::kFound);
}

TEST(FrameVerdict, ARuleReadsTheTargetsReachWhenOnWithAReach) {
    FrameRules rules;  // the default: both rules read it
    EXPECT_TRUE(ReadsTheTargetsReach(rules));
    rules.lost_after_failed_fits = 0;
    EXPECT_TRUE(ReadsTheTargetsReach(rules)) << "the recovery's condition alone";
    rules.recovery_at_target_depth_needs_reach = false;
    EXPECT_FALSE(ReadsTheTargetsReach(rules));
    rules.lost_after_failed_fits = 1;
    EXPECT_TRUE(ReadsTheTargetsReach(rules)) << "the failed-fit rule alone";
    rules.lost_after_failed_fits_reach_mm = 0;
    rules.recovery_at_target_depth_needs_reach = true;
    EXPECT_FALSE(ReadsTheTargetsReach(rules)) << "no reach: nothing to follow";
    rules.lost_after_failed_fits_reach_mm = 60;
    rules.lost_after_failed_fits = 0;
    rules.recovery_ratio_at_target_depth = 0;
    EXPECT_FALSE(ReadsTheTargetsReach(rules)) << "the recovery off, its condition unread";
}

TEST(FrameVerdict, EachVerdictNamesTheRuleThatDecidedIt) {
    // The rule named, and the presence it implies.
    const auto decided = [](const FrameEvidence& e, const FrameRules& rules, VerdictRule rule) {
        const FrameVerdict v = Judge(e, rules);
        const bool present = rule == VerdictRule::kTracked || rule == VerdictRule::kFound ||
                             rule == VerdictRule::kFoundAtTargetDepth ||
                             rule == VerdictRule::kNoPresenceTest;
        EXPECT_EQ(v.present, present) << static_cast<int>(rule);
        EXPECT_EQ(static_cast<int>(v.rule), static_cast<int>(rule));
        return v.rule == rule;
    };
    const FrameRules rules;  // the defaults
    EXPECT_TRUE(decided(Cues(false, false), rules, VerdictRule::kTracked));
    EXPECT_TRUE(decided(Cues(true, false), rules, VerdictRule::kTracked)) << "one cue keeps it";
    EXPECT_TRUE(decided(Cues(true, true), rules, VerdictRule::kLostByCues));
    EXPECT_TRUE(decided(Cues(false, false, 0.9f), rules, VerdictRule::kHidden));
    EXPECT_TRUE(decided(Cues(false, false, 0.9f, true), rules, VerdictRule::kHidden));
    FrameEvidence failed = Cues(true, false);
    failed.failed_fits = 1;
    failed.out_of_reach = true;
    EXPECT_TRUE(decided(failed, rules, VerdictRule::kLostByFailedFits));
    failed.out_of_reach = false;
    EXPECT_TRUE(decided(failed, rules, VerdictRule::kTracked)) << "within reach";
    FrameEvidence behind = Cues(false, false, 0, true);
    behind.behind = true;
    EXPECT_TRUE(decided(behind, rules, VerdictRule::kBehind));
    EXPECT_TRUE(decided(Cues(false, false, 0, true), rules, VerdictRule::kFound));
    FrameEvidence weak = Cues(true, false, 0, true);
    weak.cues.q = 0.5f;
    EXPECT_TRUE(decided(weak, rules, VerdictRule::kStillLost));
    weak.at_target_depth = true;
    EXPECT_TRUE(decided(weak, rules, VerdictRule::kFoundAtTargetDepth));
    weak.out_of_reach = true;
    EXPECT_TRUE(decided(weak, rules, VerdictRule::kOutOfReach)) << "out of the target's reach";
    FrameEvidence hidden_behind = behind;
    hidden_behind.occluder_ratio = 0.9f;
    EXPECT_TRUE(decided(hidden_behind, rules, VerdictRule::kBehind)) << "behind named first";
    FrameEvidence tracked_behind = Cues(false, false);
    tracked_behind.behind = true;
    FrameRules lost_behind;
    lost_behind.tracked_behind = FrameRules::kTrackedBehindLost;
    EXPECT_TRUE(decided(tracked_behind, lost_behind, VerdictRule::kBehind));
    EXPECT_TRUE(decided(tracked_behind, rules, VerdictRule::kTracked)) << "not_confident";
    FrameRules none;
    none.use_presence_test = false;
    EXPECT_TRUE(decided(Cues(true, true), none, VerdictRule::kNoPresenceTest));
}

TEST(FrameVerdict, ATrackedBoxBehindTheTargetCostsWhatTrackedBehindSays) {
    FrameEvidence behind = Cues(false, false, 0);  // tracked, no cue fired: confident
    behind.behind = true;
    FrameRules rules;
    EXPECT_EQ(rules.tracked_behind, FrameRules::kTrackedBehindNotConfident) << "the default";
    rules.tracked_behind = FrameRules::kTrackedBehindIgnored;
    const FrameVerdict ignored = Judge(behind, rules);
    EXPECT_TRUE(ignored.present);
    EXPECT_TRUE(ignored.confident);

    rules.tracked_behind = FrameRules::kTrackedBehindNotConfident;
    const FrameVerdict doubted = Judge(behind, rules);
    EXPECT_TRUE(doubted.present);
    EXPECT_TRUE(doubted.learn_filter) << "it learns as any present frame";
    EXPECT_TRUE(doubted.learn_histograms);
    EXPECT_FALSE(doubted.confident) << "it keeps no view and no reference depth";
    FrameEvidence there = behind;
    there.behind = false;
    EXPECT_TRUE(Judge(there, rules).confident);

    rules.tracked_behind = FrameRules::kTrackedBehindLost;
    const FrameVerdict lost = Judge(behind, rules);
    EXPECT_FALSE(lost.present);
    EXPECT_FALSE(lost.learn_filter);
    EXPECT_FALSE(lost.learn_histograms);
    EXPECT_FALSE(lost.confident);
    EXPECT_TRUE(Judge(there, rules).present);

    // A lost target's re-detection is the depth gate's: tracked_behind does not read it.
    FrameEvidence redetected = Cues(false, false, 0, true);
    redetected.behind = true;
    FrameRules no_gate;
    no_gate.redetection_needs_target_depth = false;
    for (const int rule :
         {FrameRules::kTrackedBehindNotConfident, FrameRules::kTrackedBehindLost}) {
        no_gate.tracked_behind = rule;
        EXPECT_TRUE(Judge(redetected, no_gate).present);
        EXPECT_TRUE(Judge(redetected, no_gate).confident);
    }
}

TEST(FrameVerdict, WithoutThePresenceTestTheTargetIsAlwaysPresent) {
    FrameRules off;
    off.use_presence_test = false;
    const FrameVerdict v = Judge(Cues(true, true, 0.6f, true), off);
    EXPECT_TRUE(v.present);
    EXPECT_TRUE(v.covered);
    EXPECT_FALSE(v.learn_filter) << "the occluder cue still pauses learning";
    const FrameVerdict clean = Judge(Cues(true, true), off);
    EXPECT_TRUE(clean.learn_filter) << "the presence cues are not measured";
    EXPECT_TRUE(clean.confident);
}

}  // namespace
}  // namespace rgbdbench::otr
