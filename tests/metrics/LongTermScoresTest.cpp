#include "metrics/LongTermScores.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>

#include "metrics/Evaluation.h"

namespace rgbdbench::metrics {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

LongTermFrame Frame(bool visible, bool reported, double overlap, double confidence) {
    return LongTermFrame{visible, reported, overlap, confidence};
}

TEST(LongTermScores, HandExampleSingleSequence) {
    // 4 frames with the target visible; thresholds 0.9, 0.8, 0.7, 0.3.
    const std::vector<LongTermFrame> frames = {
        Frame(true, true, 0.8, 0.9), Frame(true, true, 0.6, 0.7),
        Frame(true, false, 0.0, 0.1),  // reports absent: never selected
        Frame(false, true, 0.0, 0.8),  // false alarm: overlap 0 when selected
        Frame(true, true, 0.1, 0.3)};
    const LongTermCurve curve = ComputeLongTermCurve({frames}, Averaging::kPerSequence);
    EXPECT_THAT(curve.thresholds, ElementsAre(0.9, 0.8, 0.7, 0.3));
    // tau = 0.9: Pr 0.8, Re 0.2; 0.8: Pr 0.4, Re 0.2; 0.7: Pr 1.4/3, Re 0.35; 0.3: Pr = Re = 0.375.
    EXPECT_DOUBLE_EQ(curve.precision[1], 0.4);
    EXPECT_DOUBLE_EQ(curve.recall[3], 0.375);
    const LongTermScores best = ComputeLongTermScores(curve);
    EXPECT_DOUBLE_EQ(best.precision, 7.0 / 15.0);
    EXPECT_DOUBLE_EQ(best.recall, 7.0 / 20.0);
    EXPECT_DOUBLE_EQ(best.f, 0.4);
    EXPECT_EQ(best.threshold, 0.7);
}

// "a": 1 frame, IoU 1, confidence 1. "b": 2 visible frames, one found with IoU 0.5 at
// confidence 0.5, one reported absent.
std::vector<TrackedSequence> TwoSequences() {
    TrackedSequence a{"a", {Box{0, 0, 10, 10}}, {Box{0, 0, 10, 10}}, {1.0}, {}, {}};
    TrackedSequence b{"b",
                      {Box{0, 0, 10, 10}, Box{0, 0, 10, 10}},
                      {Box{0, 0, 10, 5}, std::nullopt},
                      {0.5, 0.0},
                      {},
                      {}};
    return {a, b};
}

TEST(LongTermScores, PerSequenceAveragingAndPoolingDiffer) {
    // Per sequence, tau = 0.5: Pr (1 + 0.5) / 2, Re (1 + 0.25) / 2 -> F = 15/22 (tau = 1 gives
    // F = 2/3, "b" selecting nothing has Pr 1). Pooled, tau = 0.5: Pr 0.75, Re 1.5/3 -> F 0.6.
    const Scores averaged = EvaluateTracker(GetMetricProfile("vot_lt"), TwoSequences()).overall;
    EXPECT_DOUBLE_EQ(averaged.lt_precision, 0.75);
    EXPECT_DOUBLE_EQ(averaged.lt_recall, 0.625);
    EXPECT_DOUBLE_EQ(averaged.lt_f, 15.0 / 22.0);
    EXPECT_EQ(averaged.lt_threshold, 0.5);

    const Scores pooled = EvaluateTracker(GetMetricProfile("stc"), TwoSequences()).overall;
    EXPECT_DOUBLE_EQ(pooled.lt_precision, 0.75);
    EXPECT_DOUBLE_EQ(pooled.lt_recall, 0.5);
    EXPECT_DOUBLE_EQ(pooled.lt_f, 0.6);
}

TEST(LongTermScores, MissingConfidenceMeansOneWhenReportedZeroWhenAbsent) {
    TrackedSequence s = TwoSequences()[1];
    s.confidence.clear();
    const auto frames = MakeLongTermFrames(s, PixelConvention::kContinuous, true);
    ASSERT_EQ(frames.size(), 2u);
    EXPECT_EQ(frames[0].confidence, 1.0);
    EXPECT_DOUBLE_EQ(frames[0].overlap, 0.5);
    EXPECT_EQ(frames[1].confidence, 0.0);
    EXPECT_FALSE(frames[1].target_reported);
    EXPECT_TRUE(frames[1].target_visible);
}

TEST(LongTermScores, NothingReportedGivesZeros) {
    const LongTermCurve curve =
        ComputeLongTermCurve({{Frame(true, false, 0, 0)}}, Averaging::kFramesPooled);
    EXPECT_TRUE(curve.thresholds.empty());
    const LongTermScores s = ComputeLongTermScores(curve);
    EXPECT_EQ(s.f, 0.0);
    EXPECT_EQ(s.precision, 0.0);
}

TEST(LongTermScores, ReportedBoxNeedsAFiniteConfidence) {
    TrackedSequence s = TwoSequences()[0];
    s.confidence = {std::numeric_limits<double>::quiet_NaN()};
    EXPECT_THAT([&] { MakeLongTermFrames(s, PixelConvention::kContinuous, true); },
                ThrowsMessage<std::invalid_argument>(HasSubstr("sequence 'a', frame 0")));
}

}  // namespace
}  // namespace rgbdbench::metrics
