// The presence test on given peak responses and mask-area ratios.
#include "core/PresenceTest.h"

#include <gtest/gtest.h>

namespace rgbdbench::otr {
namespace {

TEST(PresenceTest, FiresWhenResponseAndMaskCollapseAndRecovers) {
    PresenceTest test;
    for (int i = 0; i < 40; ++i) EXPECT_TRUE(test.Decide(0.5f, 0.7f).present);
    EXPECT_EQ(test.HistorySize(), 30u);
    EXPECT_NEAR(test.HistoryMean(), 0.5f, 1e-6f);
    // Target replaced by background: both cues fire; lost frames do not enter the history.
    for (int i = 0; i < 10; ++i) {
        const PresenceDecision d = test.Decide(0.1f, 0.02f);
        EXPECT_FALSE(d.present);
        EXPECT_NEAR(d.q, 0.2f, 1e-5f);
    }
    EXPECT_NEAR(test.HistoryMean(), 0.5f, 1e-6f);
    // It comes back.
    EXPECT_TRUE(test.Decide(0.45f, 0.6f).present);
}

TEST(PresenceTest, TheAuthorsMeanHoldsThisFramesPeakWhichIsAThresholdShift) {
    PresenceOptions theirs_options;
    theirs_options.history_includes_current = true;
    PresenceTest ours, theirs(theirs_options);
    const int n = 30;
    for (int i = 0; i < n; ++i) {
        ours.Remember(1.0f);
        theirs.Remember(1.0f);
    }
    // History mean 1, peak 0.5: ours 0.5 / 1; theirs 0.5 / ((30 + 0.5) / 31).
    EXPECT_NEAR(ours.Measure(0.5f, 1.0f).q, 0.5f, 1e-6f);
    EXPECT_NEAR(theirs.Measure(0.5f, 1.0f).q, 0.5f * 31.0f / 30.5f, 1e-6f);
    // Their cue fires below tau = 0.67 exactly where ours fires below tau n / (n + 1 - tau).
    const float tau = 0.67f, shifted = tau * n / (n + 1 - tau);
    EXPECT_LT(shifted, tau);
    for (const float q : {shifted - 1e-3f, shifted + 1e-3f}) {
        EXPECT_EQ(theirs.Measure(q, 1.0f).response_cue, q < shifted) << q;
        EXPECT_EQ(ours.Measure(q, 1.0f).response_cue, q < tau) << q;
    }
    // An empty history gives q = 1 either way.
    EXPECT_FLOAT_EQ(PresenceTest(theirs_options).Measure(0.3f, 1.0f).q, 1.0f);
}

TEST(PresenceTest, EitherCueAloneMeansLostUnlessBothAreRequired) {
    PresenceOptions either;
    either.lost_needs_both_cues = false;
    PresenceTest paper(either);  // present only if both tests pass
    PresenceTest lenient;        // docs/otr.md: lost only when both cues fire
    for (int i = 0; i < 5; ++i) {
        paper.Decide(1.0f, 0.5f);
        lenient.Decide(1.0f, 0.5f);
    }
    EXPECT_FALSE(paper.Decide(0.5f, 0.5f).present);   // response cue only
    EXPECT_FALSE(paper.Decide(1.0f, 0.05f).present);  // area cue only
    EXPECT_TRUE(lenient.Decide(0.5f, 0.5f).present);
    EXPECT_TRUE(lenient.Decide(1.0f, 0.05f).present);
    EXPECT_FALSE(lenient.Decide(0.5f, 0.05f).present);
}

TEST(PresenceTest, ReportsWhichCueFired) {
    PresenceTest test;
    for (int i = 0; i < 5; ++i) test.Decide(1.0f, 0.5f);
    const PresenceDecision area = test.Decide(1.0f, 0.05f);
    EXPECT_TRUE(area.present);
    EXPECT_TRUE(area.area_cue);
    EXPECT_FALSE(area.response_cue);
    const PresenceDecision response = test.Decide(0.5f, 0.5f);
    EXPECT_TRUE(response.present);
    EXPECT_TRUE(response.response_cue);
    EXPECT_FALSE(response.area_cue);
}

TEST(PresenceTest, TheAreaCueAloneNeverRecoversALostTarget) {
    PresenceOptions response_only;
    response_only.recovery_needs_both_cues = false;
    PresenceTest both, reference(response_only);
    for (int i = 0; i < 10; ++i) {
        both.Decide(1.0f, 0.6f);
        reference.Decide(1.0f, 0.6f);
    }
    // A background patch that fills the box (area passes) but does not respond like the target.
    EXPECT_FALSE(both.DecideRecovery(0.3f, 0.9f).present);
    EXPECT_FALSE(reference.DecideRecovery(0.3f, 0.9f).present);
    EXPECT_EQ(both.HistorySize(), 10u);  // lost frames stay out of the history
    // The target's response without its mask: the reference rule takes it, the paper's not.
    EXPECT_FALSE(both.DecideRecovery(0.9f, 0.05f).present);
    EXPECT_TRUE(reference.DecideRecovery(0.9f, 0.05f).present);
    // Both cues pass.
    EXPECT_TRUE(both.DecideRecovery(0.9f, 0.6f).present);
    EXPECT_EQ(both.HistorySize(), 11u);
}

TEST(PresenceTest, AHiddenTargetIsLostWhateverTheCuesSay) {
    PresenceTest test;
    for (int i = 0; i < 5; ++i) test.Decide(1.0f, 0.5f);
    EXPECT_FALSE(test.Decide(1.0f, 0.5f, true).present);
    EXPECT_FALSE(test.DecideRecovery(1.0f, 0.5f, true).present);
    EXPECT_EQ(test.HistorySize(), 5u);
    EXPECT_TRUE(test.DecideRecovery(1.0f, 0.5f).present);
}

TEST(PresenceTest, RescalingTheHistoryScalesItsMeanAndKeepsTheRatiosOfTheNewFilter) {
    PresenceTest test;
    for (float peak : {1.0f, 2.0f, 3.0f}) test.Remember(peak);
    EXPECT_FLOAT_EQ(test.HistoryMean(), 2.0f);
    test.Rescale(2.0f);  // a filter with twice the typical peak took over
    EXPECT_FLOAT_EQ(test.HistoryMean(), 4.0f);
    EXPECT_FLOAT_EQ(test.Measure(2.0f, 1.0f).q, 0.5f);
    EXPECT_EQ(test.HistorySize(), 3u);
}

TEST(PresenceTest, EmptyHistoryMeansRatioOne) {
    PresenceTest test;
    const PresenceDecision d = test.Decide(0.01f, 0.5f);
    EXPECT_TRUE(d.present);
    EXPECT_FLOAT_EQ(d.q, 1.0f);
}

}  // namespace
}  // namespace rgbdbench::otr
