#include "metrics/ThresholdCurve.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <limits>

namespace rgbdbench::metrics {
namespace {

using ::testing::ElementsAre;

TEST(SuccessCurve, StrictAndNonStrictDifferExactlyAtTheThreshold) {
    const std::vector<double> overlaps = {0.5, 0.5, 0.7, 0.2};
    EXPECT_THAT(ComputeSuccessCurve(overlaps, {0.5}, /*strict=*/true), ElementsAre(0.25));
    EXPECT_THAT(ComputeSuccessCurve(overlaps, {0.5}, /*strict=*/false), ElementsAre(0.75));
    EXPECT_THAT(ComputeSuccessCurve(overlaps, {0.0, 0.2, 1.0}, true), ElementsAre(1.0, 0.75, 0.0));
}

TEST(SuccessCurve, NoFramesGiveZeros) {
    EXPECT_THAT(ComputeSuccessCurve({}, {0.0, 0.5}, true), ElementsAre(0.0, 0.0));
}

TEST(PrecisionCurve, CountsErrorsUpToAndIncludingTheThreshold) {
    const std::vector<double> errors = {20.0, 20.5, std::numeric_limits<double>::infinity(), 3.0};
    EXPECT_THAT(ComputePrecisionCurve(errors, {0.0, 3.0, 20.0, 50.0}),
                ElementsAre(0.0, 0.25, 0.5, 0.75));
}

TEST(AreaUnderCurve, IsTheMeanOfTheSamples) {
    EXPECT_DOUBLE_EQ(ComputeAreaUnderCurve({1.0, 0.5, 0.0, 0.5}), 0.5);
    EXPECT_EQ(ComputeAreaUnderCurve({}), 0.0);
}

}  // namespace
}  // namespace rgbdbench::metrics
