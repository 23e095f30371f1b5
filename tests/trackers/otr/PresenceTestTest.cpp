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

TEST(PresenceTest, EitherCueAloneMeansLostUnlessBothAreRequired) {
    PresenceOptions either;
    either.lost_needs_both_cues = false;
    PresenceTest paper(either);  // present only if both tests pass
    PresenceTest lenient;        // ALGORITHM.md: lost only when both cues fire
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

TEST(PresenceTest, EmptyHistoryMeansRatioOne) {
    PresenceTest test;
    const PresenceDecision d = test.Decide(0.01f, 0.5f);
    EXPECT_TRUE(d.present);
    EXPECT_FLOAT_EQ(d.q, 1.0f);
}

}  // namespace
}  // namespace rgbdbench::otr
