#include "metrics/Evaluation.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <stdexcept>

namespace rgbdbench::metrics {
namespace {

using ::testing::Each;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

const MaybeBox kTarget = Box{10, 10, 20, 20};
const MaybeBox kElsewhere = Box{100, 100, 20, 20};  // IoU 0 with kTarget, centre error > 20 px
const MaybeBox kAbsent = std::nullopt;

TrackedSequence MakeSequence(std::string name, std::vector<MaybeBox> truth,
                             std::vector<MaybeBox> prediction,
                             std::vector<std::string> categories = {}) {
    TrackedSequence s;
    s.name = std::move(name);
    s.ground_truth = std::move(truth);
    s.prediction = std::move(prediction);
    s.categories = std::move(categories);
    return s;
}

TEST(EvaluateTracker, PerfectTrackerUnderOtbScoresTwentyOverTwentyOne) {
    const auto seq =
        MakeSequence("perfect", {kTarget, kTarget, kTarget}, {kTarget, kTarget, kTarget});
    const Scores s = EvaluateTracker(GetMetricProfile("otb"), {seq}).overall;
    EXPECT_DOUBLE_EQ(s.auc, 20.0 / 21.0);  // IoU 1 fails the strict test at t = 1
    EXPECT_EQ(s.success_curve.back(), 0.0);
    EXPECT_EQ(s.success_rate, 1.0);
    EXPECT_EQ(s.average_overlap, 1.0);
    EXPECT_EQ(s.precision, 1.0);
    EXPECT_THAT(s.precision_curve, Each(1.0));
    EXPECT_EQ(s.frame_count, 3);
}

// Sequence "short": 1 frame with IoU 1; sequence "long": 3 frames with IoU 0.
std::vector<TrackedSequence> ShortGoodLongBad() {
    return {MakeSequence("short", {kTarget}, {kTarget}),
            MakeSequence("long", {kTarget, kTarget, kTarget}, {kElsewhere, kAbsent, kElsewhere})};
}

TEST(EvaluateTracker, PooledAndPerSequenceAveragingDiffer) {
    const Scores pooled = EvaluateTracker(GetMetricProfile("stc"), ShortGoodLongBad()).overall;
    const Scores averaged =
        EvaluateTracker(GetMetricProfile("stc_per_sequence"), ShortGoodLongBad()).overall;
    // Pooled: 1 of 4 frames passes each t < 1. Per sequence: mean of 20/21 and 0.
    EXPECT_DOUBLE_EQ(pooled.auc, 5.0 / 21.0);
    EXPECT_DOUBLE_EQ(averaged.auc, 10.0 / 21.0);
    EXPECT_DOUBLE_EQ(pooled.average_overlap, 0.25);
    EXPECT_DOUBLE_EQ(averaged.average_overlap, 0.5);
    EXPECT_DOUBLE_EQ(pooled.precision, 0.25);
    EXPECT_DOUBLE_EQ(averaged.precision, 0.5);
    EXPECT_DOUBLE_EQ(averaged.success_curve[0], 0.5);
    EXPECT_EQ(pooled.frame_count, 4);
    EXPECT_EQ(averaged.frame_count, 4);
    EXPECT_EQ(averaged.sequence_count, 2);
}

// Frames: hit, missed target (type I), false alarm (type II), both absent, hit.
TrackedSequence ErrorTypes() {
    return MakeSequence("errors", {kTarget, kTarget, kAbsent, kAbsent, kTarget},
                        {kTarget, kAbsent, kTarget, kAbsent, kTarget});
}

TEST(EvaluateTracker, PtbErrorTypesAndBothAbsentFrames) {
    const Scores s = EvaluateTracker(GetMetricProfile("ptb"), {ErrorTypes()}).overall;
    EXPECT_DOUBLE_EQ(s.type1_error_rate, 1.0 / 3.0);  // 1 missed of 3 visible
    EXPECT_DOUBLE_EQ(s.type2_error_rate, 1.0 / 2.0);  // 1 false alarm of 2 absent
    EXPECT_EQ(s.frame_count, 5);
    EXPECT_DOUBLE_EQ(s.average_overlap, 3.0 / 5.0);  // overlaps 1, 0, 0, 1, 1
    EXPECT_DOUBLE_EQ(s.success_rate, 3.0 / 5.0);
    EXPECT_DOUBLE_EQ(s.precision, 2.0 / 3.0);  // absent target: not in precision
}

TEST(EvaluateTracker, BothAbsentFramesCanBeExcluded) {
    MetricProfile profile = GetMetricProfile("ptb");
    profile.both_absent_counts_as_one = false;
    const Scores s = EvaluateTracker(profile, {ErrorTypes()}).overall;
    EXPECT_EQ(s.frame_count, 4);
    EXPECT_DOUBLE_EQ(s.average_overlap, 2.0 / 4.0);
    EXPECT_DOUBLE_EQ(s.type2_error_rate, 1.0 / 2.0);  // error types count every frame
}

TEST(EvaluateTracker, FirstFrameCanBeLeftOut) {
    MetricProfile profile = GetMetricProfile("stc");
    const auto seq = MakeSequence("s", {kTarget, kTarget}, {kTarget, kElsewhere});
    EXPECT_DOUBLE_EQ(EvaluateTracker(profile, {seq}).overall.average_overlap, 0.5);
    profile.score_first_frame = false;
    const Scores s = EvaluateTracker(profile, {seq}).overall;
    EXPECT_EQ(s.frame_count, 1);
    EXPECT_EQ(s.average_overlap, 0.0);
}

TEST(EvaluateTracker, ASequenceCountsInEachOfItsCategories) {
    auto sequences = ShortGoodLongBad();
    sequences[0].categories = {"small", "fast"};
    sequences[1].categories = {"fast", "fast"};  // listed twice, counted once
    const TrackerEvaluation e = EvaluateTracker(GetMetricProfile("stc"), sequences);
    ASSERT_EQ(e.per_category.size(), 2u);
    EXPECT_EQ(e.per_category.at("small").sequence_count, 1);
    EXPECT_EQ(e.per_category.at("fast").sequence_count, 2);
    EXPECT_EQ(e.per_category.at("fast").frame_count, 4);
    EXPECT_DOUBLE_EQ(e.per_category.at("small").auc, 20.0 / 21.0);
    EXPECT_DOUBLE_EQ(e.per_category.at("fast").auc, 5.0 / 21.0);
    ASSERT_EQ(e.per_sequence.size(), 2u);
    EXPECT_EQ(e.per_sequence.at("long").auc, 0.0);
    EXPECT_EQ(e.per_sequence.at("short").sequence_count, 1);
}

TEST(EvaluateTracker, RejectsInconsistentSequencesNamingThem) {
    const MetricProfile profile = GetMetricProfile("stc");
    const auto mismatched = MakeSequence("bag_move", {kTarget, kTarget}, {kTarget});
    EXPECT_THAT([&] { EvaluateTracker(profile, {mismatched}); },
                ThrowsMessage<std::invalid_argument>(HasSubstr("'bag_move'")));

    auto bad_confidence = MakeSequence("cup", {kTarget}, {kTarget});
    bad_confidence.confidence = {0.5, 0.5};
    EXPECT_THAT([&] { EvaluateTracker(profile, {bad_confidence}); },
                ThrowsMessage<std::invalid_argument>(HasSubstr("'cup'")));

    const auto twice = MakeSequence("cup", {kTarget}, {kTarget});
    EXPECT_THAT(
        [&] {
            EvaluateTracker(profile, {twice, twice});
        },
        ThrowsMessage<std::invalid_argument>(HasSubstr("'cup' is given twice")));
}

}  // namespace
}  // namespace rgbdbench::metrics
