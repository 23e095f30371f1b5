// The VOT toolkit's long-term analysis (vot/analysis/longterm.py). Every expected number is
// worked out by hand from the toolkit's definitions (the comments show the arithmetic).
#include "metrics/VotToolkitLongTerm.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "metrics/Evaluation.h"

namespace rgbdbench::metrics {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

constexpr double kInf = std::numeric_limits<double>::infinity();
const Box kTarget{10, 10, 20, 20};

// 5 frames in a 100 x 100 image:
//  0: initialisation (the toolkit: empty region, confidence 0, target visible) -> overlap 0
//  1: exact box, confidence 0.9                                           -> overlap 1
//  2: box shifted by 10 px in x and y, confidence 0.6                     -> overlap 1/7
//  3: target absent, tracker reports absent, confidence 0.2               -> overlap 1
//  4: target visible, tracker reports absent, confidence 0.1              -> overlap 0
TrackedSequence SequenceA() {
    TrackedSequence s;
    s.name = "a";
    s.ground_truth = {kTarget, kTarget, kTarget, std::nullopt, kTarget};
    s.prediction = {kTarget, kTarget, Box{20, 20, 20, 20}, std::nullopt, std::nullopt};
    s.confidence = {1.0, 0.9, 0.6, 0.2, 0.1};
    s.image_size = {100, 100};
    return s;
}

// The target never visible: frame 1 a false alarm (overlap 0), frame 2 a correct absence
// (overlap 1), both at confidence 0.5.
TrackedSequence SequenceB() {
    TrackedSequence s;
    s.name = "b";
    s.ground_truth = {std::nullopt, std::nullopt, std::nullopt};
    s.prediction = {std::nullopt, kTarget, std::nullopt};
    s.confidence = {1.0, 0.5, 0.5};
    s.image_size = {100, 100};
    return s;
}

TEST(VotToolkitLongTerm, FramesAsTheToolkitSeesThem) {
    const VotToolkitSequence a = MakeVotToolkitSequence(SequenceA());
    EXPECT_THAT(a.overlaps, ElementsAre(0.0, 1.0, 1.0 / 7.0, 1.0, 0.0));
    EXPECT_THAT(a.confidences, ElementsAre(0.0, 0.9, 0.6, 0.2, 0.1));
    EXPECT_EQ(a.visible_count, 4);
}

TEST(VotToolkitLongTerm, ThresholdsAreAllConfidencesWhenFew) {
    TrackedSequence s = SequenceA();
    s.confidence[2] = std::nan("");  // left out of the thresholds
    const auto thresholds = DetermineVotToolkitThresholds({MakeVotToolkitSequence(s)}, 100);
    EXPECT_THAT(thresholds, ElementsAre(kInf, 0.9, 0.2, 0.1, 0.0, -kInf));
}

TEST(VotToolkitLongTerm, ThresholdsSampleTheSortedConfidences) {
    // 200 confidences 1..200, sorted descending s[k] = 200 - k. delta = floor(200 / 98) = 2,
    // positions linspace(2, 198, 98) = 2 + i * 196 / 97, rounded: 2, 4, ..., 97, 99, 101, ...
    // (i = 48: 98.99 -> 99; i = 49: 101.01 -> 101), the last 198.
    VotToolkitSequence s;
    for (int i = 1; i <= 200; ++i) s.confidences.push_back(i);
    const auto thresholds = DetermineVotToolkitThresholds({s}, 100);
    ASSERT_EQ(thresholds.size(), 100u);
    EXPECT_EQ(thresholds[0], kInf);
    EXPECT_EQ(thresholds[1], 198.0);   // s[2]
    EXPECT_EQ(thresholds[2], 196.0);   // s[4]
    EXPECT_EQ(thresholds[49], 101.0);  // s[99]
    EXPECT_EQ(thresholds[50], 99.0);   // s[101]
    EXPECT_EQ(thresholds[98], 2.0);    // s[198]
    EXPECT_EQ(thresholds[99], -kInf);
}

TEST(VotToolkitLongTerm, PrecisionRecallAndF) {
    // Visible frames: 4 (0, 1, 2, 4). Selected frames: every frame with confidence >= tau.
    //  inf: none        -> Pr 1, Re 0, F 0
    //  0.9: {1}         -> Pr 1, Re 1/4, F 0.4
    //  0.6: {1, 2}      -> sum 8/7, Pr 4/7, Re 2/7, F 8/21
    //  0.2: {1, 2, 3}   -> sum 15/7, Pr 5/7, Re 15/28, F 30/49  (the both-absent frame counts 1)
    //  0.1: {1..4}      -> Pr 15/28, Re 15/28, F 15/28
    //  0, -inf: all 5   -> Pr 3/7, Re 15/28, F 10/21
    const VotToolkitSequence a = MakeVotToolkitSequence(SequenceA());
    const LongTermCurve curve =
        ComputeVotToolkitCurve({&a}, DetermineVotToolkitThresholds({a}, 100));
    ASSERT_EQ(curve.f.size(), 7u);
    EXPECT_DOUBLE_EQ(curve.precision[0], 1.0);
    EXPECT_DOUBLE_EQ(curve.recall[0], 0.0);
    EXPECT_DOUBLE_EQ(curve.f[1], 0.4);
    EXPECT_DOUBLE_EQ(curve.f[2], 8.0 / 21.0);
    EXPECT_DOUBLE_EQ(curve.f[4], 15.0 / 28.0);
    EXPECT_DOUBLE_EQ(curve.precision[6], 3.0 / 7.0);
    EXPECT_DOUBLE_EQ(curve.f[6], 10.0 / 21.0);
    const LongTermScores best = ComputeLongTermScores(curve);
    EXPECT_DOUBLE_EQ(best.precision, 5.0 / 7.0);
    EXPECT_DOUBLE_EQ(best.recall, 15.0 / 28.0);
    EXPECT_DOUBLE_EQ(best.f, 30.0 / 49.0);
    EXPECT_EQ(best.threshold, 0.2);
}

TEST(VotToolkitLongTerm, TheProfileDiffersFromOursOnTheSameFrames) {
    const std::vector<TrackedSequence> sequences = {SequenceA()};
    const Scores toolkit = EvaluateTracker(GetMetricProfile("vot_lt_toolkit"), sequences).overall;
    EXPECT_DOUBLE_EQ(toolkit.lt_f, 30.0 / 49.0);
    EXPECT_DOUBLE_EQ(toolkit.lt_precision, 5.0 / 7.0);
    EXPECT_DOUBLE_EQ(toolkit.lt_recall, 15.0 / 28.0);
    EXPECT_EQ(toolkit.lt_threshold, 0.2);
    // Ours: reported frames only (0, 1, 2, with the initial box at confidence 1), frame 0
    // scored: tau = 0.9 selects frames 0 and 1 -> Pr 1, Re 2/4, F 2/3.
    const Scores ours = EvaluateTracker(GetMetricProfile("vot_lt"), sequences).overall;
    EXPECT_DOUBLE_EQ(ours.lt_f, 2.0 / 3.0);
    EXPECT_DOUBLE_EQ(ours.lt_precision, 1.0);
    EXPECT_DOUBLE_EQ(ours.lt_recall, 0.5);
}

TEST(VotToolkitLongTerm, AveragesOverSequencesAndASequenceWithoutTargetBreaksRecall) {
    // Thresholds over both: inf, 0.9, 0.6, 0.5, 0.5, 0.2, 0.1, 0, 0, -inf.
    //  0.9: a Pr 1, Re 1/4; b selects nothing, Pr 1, Re 0 -> Pr 1, Re 1/8, F 2/9
    //  0.6: a Pr 4/7, Re 2/7; b Pr 1, Re 0 -> Pr 11/14, Re 1/7, F 22/91
    //  <= 0.5: b selects frames with an overlap sum of 1 over 0 visible frames: Re = inf, so
    //  the mean recall is inf and F is NaN, which max() passes over.
    const std::vector<TrackedSequence> sequences = {SequenceA(), SequenceB()};
    const TrackerEvaluation evaluation =
        EvaluateTracker(GetMetricProfile("vot_lt_toolkit"), sequences);
    const Scores& overall = evaluation.overall;
    ASSERT_EQ(overall.lt_curve.thresholds.size(), 10u);
    EXPECT_DOUBLE_EQ(overall.lt_curve.f[1], 2.0 / 9.0);
    EXPECT_EQ(overall.lt_curve.recall[3], kInf);
    EXPECT_TRUE(std::isnan(overall.lt_curve.f[3]));
    EXPECT_DOUBLE_EQ(overall.lt_f, 22.0 / 91.0);
    EXPECT_DOUBLE_EQ(overall.lt_precision, 11.0 / 14.0);
    EXPECT_DOUBLE_EQ(overall.lt_recall, 1.0 / 7.0);
    EXPECT_EQ(overall.lt_threshold, 0.6);
    // Per sequence, with the same thresholds: b's best is the first point (Pr 1, Re 0, F 0).
    const Scores& b = evaluation.per_sequence.at("b");
    EXPECT_EQ(b.lt_f, 0.0);
    EXPECT_EQ(b.lt_precision, 1.0);
    EXPECT_EQ(b.lt_threshold, kInf);
}

TEST(VotToolkitLongTerm, NeedsTheImageSize) {
    TrackedSequence s = SequenceA();
    s.image_size = {};
    EXPECT_THAT([&] { EvaluateTracker(GetMetricProfile("vot_lt_toolkit"), {s}); },
                ThrowsMessage<std::invalid_argument>(HasSubstr("sequence 'a'")));
}

}  // namespace
}  // namespace rgbdbench::metrics
