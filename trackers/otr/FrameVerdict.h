// The frame's verdict: from what the tracker measured on this frame (the presence test's two
// cues, the occluder cue, whether the target was lost before), whether the target is present
// and which of its models may learn from the frame. A pure function, so that every rule of
// "present? learn? keep a view?" is in one place and tested on its own (FrameVerdictTest).
//
// The rules, in the order they apply:
//   hidden   = the occluder cue says more than occluder_hidden_ratio of the box is in front of
//              the target: it is out of sight whatever the other cues say;
//   behind   = the box's place lies farther than the target's reference depth by more than
//              the occluder cue's margin (OccluderCue::Behind). For a lost target (with
//              redetection_needs_target_depth) the re-detected place is background, whatever
//              the other cues say; for a tracked one, tracked_behind says what it costs:
//              nothing, the confidence, or the presence;
//   present  = PresenceTest's rule on the two cues (core/PresenceTest.h: a tracked target is
//              lost when both fire, or either, per lost_needs_both_cues; a lost one is found
//              again when the response cue passes, and the area cue too per
//              recovery_needs_both_cues) and neither hidden nor behind (a tracked target:
//              only with tracked_behind "lost"); a tracked one is also lost when the response
//              cue fires, the pre-image's fit failed on the last lost_after_failed_fits
//              frames and its box's pixels lie out of the target's reach in depth
//              (lost_after_failed_fits_reach_mm); a lost one is also found again at its own
//              depth with q >= recovery_ratio_at_target_depth (nothing covering it, the area
//              cue passing, and with recovery_at_target_depth_needs_reach within its reach);
//              always true without the presence test;
//   covered  = more than occluder_ratio_threshold of the box is in front of the target;
//   doubtful = the response cue fired and freeze_learning_on_response_cue;
//   learn the filter (its channel weights and the scale model): present, not doubtful, not
//              covered, and not (the area cue fired and freeze_learning_on_area_cue);
//   learn the histograms (colour and depth): present, not covered, and not doubtful (unless
//              response_cue_freezes_histograms is false);
//   confident = present and no cue fired (neither presence cue, not covered, not behind
//              with tracked_behind "not_confident"): only then
//              is a view kept (a view-specific snapshot may be stored; ViewSnapshots decides on
//              the aspect and the novelty, the tracker on the pre-image's fit), may a snapshot
//              take over from the current filter, and is the occluder cue's reference depth
//              taken again. So a snapshot never makes a doubtful frame "present".
#pragma once

#include "core/PresenceTest.h"

namespace rgbdbench::otr {

// The verdict's own switches and thresholds (the presence cues' are PresenceOptions').
struct FrameRules {
    bool use_presence_test = true;  // false: always present, the presence cues never fire
    // While the target is present but a cue fires, the filter, its channel weights, the scale
    // model and the snapshots do not learn from the frame. The area cue: the reference
    // implementation's rule (its tracker_update_flag; unlike the reference, the histograms
    // still learn, else a target approaching faster than the depth histogram follows never
    // regains its mask). The response cue (ours): the histograms pause too.
    bool freeze_learning_on_area_cue = true;
    bool freeze_learning_on_response_cue = false;
    // With freeze_learning_on_response_cue: the histograms pause too (false: only what the
    // area cue freezes, the filter, its weights and the scale model).
    bool response_cue_freezes_histograms = true;
    // The occluder cue (ours, core/OccluderCue.h): above occluder_ratio_threshold of the box
    // in front of the target nothing learns from the frame (histograms included); above
    // occluder_hidden_ratio the target is hidden (1 turns hiding off).
    bool use_occluder_cue = true;
    float occluder_ratio_threshold = 0.3f;
    float occluder_hidden_ratio = 0.5f;
    // A lost target is not found again where depth puts it behind itself (ours): farther than
    // the occluder cue's reference by more than its margin (200 mm, growing 30 mm per frame
    // without a refresh). The hidden rule bounds how much nearer a re-acquired target can be;
    // this bounds how much farther, so that a background patch the filter answers on is not
    // taken for the target (and its depth for the target's). The reference is kept with
    // use_occluder_cue false too, so the gate still applies. Its margin grows while the
    // reference is stale, so after about (distance to the background - 200 mm) / 30 mm lost
    // frames the background passes it again. Measured on seven renderings of the suite: seeds
    // 4-5 +0.028 success for full OTR (ball_handheld, both seeds; s4/ball_fast in every
    // variant), seeds 1-3 +0.001 (two sequences change), seeds 6-7 unchanged (docs/results.md,
    // "Seven seeds at 8899057").
    bool redetection_needs_target_depth = true;
    // A tracked target's box whose place lies behind its reference depth (ours; the gate's
    // test, with the depth of the box's segmented pixels, on frames that were not lost): the
    // filter has slipped onto the background, which it may answer on with a confident peak.
    // Confident, that frame would take the occluder cue's reference there, and the target,
    // nearer, would then read as its own occluder until the margin has grown past the
    // background's distance (traced on the default suite's s6/ball_handheld, docs/results.md).
    //   kTrackedBehindIgnored: nothing follows.
    //   kTrackedBehindNotConfident (the default): the frame is not confident (it keeps no view,
    //     no snapshot takes over with snapshot_takeover_needs_confidence, the reference is not
    //     taken there) but learns as any present frame. The margin still grows on such frames,
    //     so a filter that stays on a background d mm behind is confident again after about
    //     (d - 200) / 30 frames.
    //   kTrackedBehindLost: the target is lost, as a re-detection there would be. Measured with
    //     the box centre's depth, it gained 0.010 / 0.016 / 0.017 success over seven renderings
    //     (carton_orbit, toy_turntable: a filter that drifted off the target is re-detected)
    //     but lost thin or edge-on targets whose box centre falls on the background (book_turn,
    //     bottle_tipping; the rendered turn of OtrTrackerSnapshots on 15 of 45 frames); with
    //     the segmented pixels' depth it gains nothing (docs/results.md).
    enum { kTrackedBehindIgnored = 0, kTrackedBehindNotConfident = 1, kTrackedBehindLost = 2 };
    int tracked_behind = kTrackedBehindNotConfident;
    // A lost target is also found again where the re-detection's place lies at the target's
    // reference depth (its segmented pixels' median, else the box centre's, within the occluder
    // cue's base margin of 200 mm either way), nothing covers it, the area cue passes and q is
    // at least this, below presence_ratio_threshold (ours; 0: off, the response alone decides).
    // A target that turned while lost (a book showing its back, a kettle its other side)
    // answers its filter at about half the typical peak, and the response alone waited for the
    // first view to come back; at its own depth the place is the target far more often than a
    // background patch. Once found it learns the new view; the frame is not confident (no
    // snapshot is stored from it, no new reference depth), but as on every re-detection the
    // filter that found it takes over (with redetection_snapshots_only, a snapshot). The depth
    // read is of the segmented pixels, and the segmentation's depth prior favours the target's
    // depth: a box holding a few pixels at that depth can pass it, which the area cue (0.11 of
    // the box) bounds. A lookalike at the target's depth (mug_occlusions' bottle) is taken too.
    // 0.45 against off, success (docs/results.md, "A lost target found again at its own
    // depth"): seven renderings +0.011 / +0.017 / +0.013 (OTR / OTR-VS / OTR-3D-VS; book_turn
    // +0.17 to +0.20, kettle_revisit, mug_occlusions -0.04 / -0.05 for the two without
    // snapshots), brisk +0.017 / +0.017 / +0.008, exact depth +0.007 / +0.030 / +0.041, bag1
    // unchanged. On seeds 1-3, 0.35 and 0.55 gain less for OTR and OTR-VS (0.35 as much for
    // OTR-3D-VS) and 0.35 loses three times as much on mug_occlusions.
    float recovery_ratio_at_target_depth = 0.45f;
    // A tracked target is also lost when the response cue fires and the pre-image's fit has
    // failed on at least this many frames in a row (up to the last one, counted from the frame
    // after the target was found; a restarted model, after preimage_restart_after_failures
    // failed fits, starts the count again, so values from that on rarely fire): the 3D model
    // as the presence test's second witness beside the area cue (ours; 0: off; without the
    // pre-image it never applies). The area cue asks the segmentation, which takes a surface
    // of the target's colour just in front of it for the target: the mug of mug_occlusions
    // passes behind a bottle 12 cm in front of it, well inside the occluder margin, and the box
    // stays on the bottle for 200 frames, learning it until it answers at q 1.0-1.5; the
    // model, a mug, fits the bottle on none of them. The rule acts at the hand-over, while the
    // filter has not yet learnt the bottle and answers below presence_ratio_threshold; once
    // it has, nothing fires. A box drifting off the target onto the background beside it
    // (carton_orbit) is often the same case. At 1 and at any depth (reach 0) it gains on
    // every rendered suite (OTR / OTR-VS +0.037 / +0.042 over seven renderings of the default
    // suite, docs/results.md) but loses a real target: PTB bag1's bag, whose fit fails on 20
    // frames where the filter also answers weakly, is lost on 19 of them (average overlap
    // 0.813 -> 0.774), and a target turning faster than the fit follows is lost too
    // (toy_turntable -0.07, ball_handheld -0.13). Hence the depth condition below, with which
    // 1 is the default.
    int lost_after_failed_fits = 1;
    // With lost_after_failed_fits, the rule also needs depth's word: the median depth of the
    // tracked box's segmented pixels (else its centre's; never without depth there) lies more
    // than this many mm, nearer or farther, from the depth the target was followed to
    // (OccluderCue::Follow: the reference depth, moved along on tracked frames by steps
    // within reach; 0: at any depth, and recovery_at_target_depth_needs_reach has nothing to
    // ask; the reach and its growth serve that rule too). A surface that appears in front of
    // the target, as the bottle does, is a step out of reach; a target that comes nearer, tips
    // or turns a few cm per frame carries the followed depth along. Against off
    // (docs/results.md, "The failed fit and the depth together"), success OTR / OTR-VS: seven
    // renderings 0.714 / 0.698 -> 0.724 / 0.720, uneven (five) 0.719 / 0.710 -> 0.733 /
    // 0.736, brisk +0.053 / +0.053, exact depth +0.050 / +0.048, bag1 unchanged; average
    // overlap up on every suite (+0.009 to +0.044). mug_occlusions gains (+0.07 to +0.39),
    // carton_orbit and bottle_tipping a little on some suites; nothing loses. Compared with the
    // reference alone, not followed (the occluder cue's, refreshed only on confident frames,
    // with the reach grown per stale frame), the followed depth does not lose the tipping
    // bottle of bottle_tipping (average overlap -0.03 to -0.17 there) and keeps more of
    // mug_occlusions.
    float lost_after_failed_fits_reach_mm = 60.0f;
    // Added to the reach per frame on which the followed depth did not move (a cue-free frame
    // refreshes it, a tracked frame within reach moves it): how far the target may have gone
    // meanwhile; 10 mm per frame is 0.3 m/s at 30 fps.
    float lost_after_failed_fits_reach_growth_mm = 10.0f;
    // With recovery_ratio_at_target_depth and a reach (lost_after_failed_fits_reach_mm > 0),
    // that recovery also needs the re-detected place's segmented pixels within the target's
    // reach of its followed depth (OccluderCue::WithinReach; the reach grows by
    // lost_after_failed_fits_reach_growth_mm per frame while lost, so it binds only on the
    // first frames after a loss). The base margin alone (200 mm) takes mug_occlusions' bottle
    // back at q 0.45 a few frames after the rule above lost the mug at it: the bottle stands
    // 12 cm in front. Off: the base margin alone. On against off (docs/results.md, "The
    // recovery at the target's depth asks the reach too"), success OTR / OTR-VS: seven
    // renderings 0.724 / 0.720 -> 0.729 / 0.720, uneven (five) 0.733 / 0.736 -> 0.746 / 0.736,
    // brisk -0.001 / 0, exact depth +0.011 / 0, bag1 unchanged; only mug_occlusions moves (full
    // OTR -0.064 to +0.254 per rendering). It protects whatever depth was followed: where the
    // box had followed the bottle, the mug is the one refused.
    bool recovery_at_target_depth_needs_reach = true;
};

// Whether the recovery at the target's depth asks the target's reach: the recovery on, its
// condition on, and a reach to ask.
inline bool RecoveryNeedsReach(const FrameRules& rules) {
    return rules.recovery_ratio_at_target_depth > 0 && rules.recovery_at_target_depth_needs_reach &&
           rules.lost_after_failed_fits_reach_mm > 0;
}

// Whether a rule reads the target's reach in depth, so that the tracker must follow the
// target's depth (OccluderCue::Follow) on every frame.
inline bool ReadsTheTargetsReach(const FrameRules& rules) {
    return (rules.lost_after_failed_fits > 0 && rules.lost_after_failed_fits_reach_mm > 0) ||
           RecoveryNeedsReach(rules);
}

// What was measured on the frame.
struct FrameEvidence {
    bool was_lost = false;     // the target was lost before this frame (re-detection ran)
    PresenceDecision cues;     // q and the two presence cues (its `present` is not read)
    float occluder_ratio = 0;  // share of the box in front of the target, in [0, 1]
    // the box's place (a re-detection's centre, a tracked box's segmented pixels) is farther
    // than the reference depth + the margin (OccluderCue::Behind)
    bool behind = false;
    // (re-detections only) the place's depth is the reference's within the base margin
    bool at_target_depth = false;
    // frames in a row, up to the last one and since the target was last found, on which the
    // pre-image's fit failed (0 without a pre-image)
    int failed_fits = 0;
    // the place's segmented pixels lie out of the target's reach in depth
    // (OccluderCue::WithinReach); read only where a rule needs it: on a tracked frame where the
    // rest of lost_after_failed_fits holds, on a re-detection at the target's depth with
    // recovery_at_target_depth_needs_reach
    bool out_of_reach = false;
};

// Which rule decided the frame's presence (the last one JudgeFrame applied that settled it);
// the tracker reports it as the per-frame diagnostic `verdict_rule` (its number), so that a run
// says why a target was lost or found on each frame. Behind is named before hidden when both
// hold; new rules get new numbers, so that stored runs keep their meaning.
enum class VerdictRule {
    kTracked = 0,             // tracked, kept by the presence test
    kFound = 1,               // lost before, found again by the presence test
    kFoundAtTargetDepth = 2,  // lost before, found again by recovery_ratio_at_target_depth
    kLostByCues = 3,          // tracked, lost by the presence cues
    kLostByFailedFits = 4,    // tracked, lost by lost_after_failed_fits
    kHidden = 5,              // absent: the occluder cue hides it (tracked or lost before)
    kBehind = 6,              // absent: the place lies behind the target's depth
    kStillLost = 7,           // lost before and not found again by the presence cues
    kNoPresenceTest = 8,      // present: use_presence_test is false
    // lost before; recovery_ratio_at_target_depth would have found it again, but the place
    // lies out of the target's reach (recovery_at_target_depth_needs_reach)
    kOutOfReach = 9,
};

struct FrameVerdict {
    bool present = false;
    VerdictRule rule = VerdictRule::kStillLost;
    bool hidden = false;
    bool covered = false;
    bool learn_filter = false;      // filter, channel weights, scale model
    bool learn_histograms = false;  // the segmentation's colour and depth histograms
    // Present and no cue fired: a snapshot may be stored or take over, the occluder cue's
    // reference depth may be taken again.
    bool confident = false;
};

FrameVerdict JudgeFrame(const FrameEvidence& evidence, const PresenceOptions& presence,
                        const FrameRules& rules);

}  // namespace rgbdbench::otr
