#include "metrics/Overlap.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace rgbdbench::metrics {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr auto kContinuous = PixelConvention::kContinuous;
constexpr auto kInclusive = PixelConvention::kInclusive;

// For x, y, w, h boxes the two conventions agree exactly (Box.h); every case runs under both.
class IoUUnderEitherConvention : public ::testing::TestWithParam<PixelConvention> {};

TEST_P(IoUUnderEitherConvention, MatchesHandComputedValues) {
    const PixelConvention c = GetParam();
    EXPECT_DOUBLE_EQ(ComputeIoU({0, 0, 10, 10}, {0, 0, 10, 10}, c), 1.0);
    EXPECT_DOUBLE_EQ(ComputeIoU({0, 0, 10, 10}, {5, 5, 10, 10}, c), 25.0 / 175.0);
    EXPECT_DOUBLE_EQ(ComputeIoU({0, 0, 10, 10}, {2, 2, 4, 4}, c), 0.16);    // containment
    EXPECT_DOUBLE_EQ(ComputeIoU({0.5, 0, 2, 1}, {1, 0, 2, 1}, c), 0.6);     // sub-pixel
    EXPECT_DOUBLE_EQ(ComputeIoU({0, 0, 10, 10}, {10, 0, 10, 10}, c), 0.0);  // touching edges
    EXPECT_DOUBLE_EQ(ComputeIoU({0, 0, 10, 10}, {30, 30, 5, 5}, c), 0.0);   // far apart
}

TEST_P(IoUUnderEitherConvention, ZeroAndNegativeSizesOverlapNothing) {
    const PixelConvention c = GetParam();
    EXPECT_EQ(ComputeIoU({3, 3, 0, 0}, {0, 0, 10, 10}, c), 0.0);
    EXPECT_EQ(ComputeIoU({3, 3, 0, 5}, {3, 3, 0, 5}, c), 0.0);  // empty union: 0, not NaN
    EXPECT_EQ(ComputeIoU({5, 5, -4, 4}, {0, 0, 10, 10}, c), 0.0);
}

TEST_P(IoUUnderEitherConvention, CenterErrorIsTheCentreDistance) {
    const PixelConvention c = GetParam();
    EXPECT_DOUBLE_EQ(*ComputeCenterError(Box{0, 0, 10, 10}, Box{3, 4, 10, 10}, c), 5.0);
    EXPECT_DOUBLE_EQ(*ComputeCenterError(Box{0, 0, 10, 10}, Box{0, 0, 20, 10}, c), 5.0);
}

INSTANTIATE_TEST_SUITE_P(Conventions, IoUUnderEitherConvention,
                         ::testing::Values(kContinuous, kInclusive));

TEST(BoxFromCorners, InclusiveCornersAddOnePixel) {
    const Box continuous = BoxFromCorners(10, 20, 29, 59, kContinuous);
    const Box inclusive = BoxFromCorners(10, 20, 29, 59, kInclusive);
    EXPECT_EQ(continuous.w, 19);
    EXPECT_EQ(continuous.h, 39);
    EXPECT_EQ(inclusive.w, 20);
    EXPECT_EQ(inclusive.h, 40);
    EXPECT_EQ(inclusive.x, 10);
    EXPECT_EQ(inclusive.y, 20);
}

TEST(BoxFromCorners, IsWhereTheConventionChangesTheIoU) {
    auto iou = [](PixelConvention c) {
        return ComputeIoU(BoxFromCorners(0, 0, 9, 9, c), BoxFromCorners(5, 5, 14, 14, c), c);
    };
    EXPECT_DOUBLE_EQ(iou(kContinuous), 16.0 / 146.0);  // 9x9 boxes, 4x4 intersection
    EXPECT_DOUBLE_EQ(iou(kInclusive), 25.0 / 175.0);   // 10x10 boxes, 5x5 intersection
}

TEST(BoxCenter, InclusiveCentreIsHalfAPixelUpLeft) {
    const Point continuous = BoxCenter({0, 0, 10, 20}, kContinuous);
    const Point inclusive = BoxCenter({0, 0, 10, 20}, kInclusive);
    EXPECT_EQ(continuous.x, 5.0);
    EXPECT_EQ(continuous.y, 10.0);
    EXPECT_EQ(inclusive.x, 4.5);
    EXPECT_EQ(inclusive.y, 9.5);
}

TEST(IsPresent, NonFiniteBoxesAreAbsent) {
    EXPECT_TRUE(IsPresent(Box{1, 2, 3, 4}));
    EXPECT_TRUE(IsPresent(Box{1, 2, 0, 0}));
    EXPECT_FALSE(IsPresent(std::nullopt));
    EXPECT_FALSE(IsPresent(Box{kNaN, kNaN, kNaN, kNaN}));
    EXPECT_FALSE(IsPresent(Box{1, 2, kNaN, 4}));
    EXPECT_FALSE(IsPresent(Box{1, 2, 3, kInf}));
}

TEST(PascalOverlap, EveryPresenceCombination) {
    const MaybeBox box = Box{0, 0, 10, 10};
    const MaybeBox shifted = Box{5, 5, 10, 10};
    const MaybeBox nan_box = Box{kNaN, kNaN, kNaN, kNaN};
    for (bool both_absent_is_one : {true, false}) {
        SCOPED_TRACE(both_absent_is_one);
        auto overlap = [&](const MaybeBox& t, const MaybeBox& p) {
            return ComputePascalOverlap(t, p, kContinuous, both_absent_is_one);
        };
        EXPECT_DOUBLE_EQ(*overlap(box, shifted), 25.0 / 175.0);
        EXPECT_EQ(overlap(box, std::nullopt), 0.0);  // missed target
        EXPECT_EQ(overlap(std::nullopt, box), 0.0);  // false alarm
        EXPECT_EQ(overlap(box, nan_box), 0.0);
        EXPECT_EQ(overlap(nan_box, box), 0.0);
        const std::optional<double> expected_both_absent =
            both_absent_is_one ? std::optional<double>(1.0) : std::nullopt;
        EXPECT_EQ(overlap(std::nullopt, std::nullopt), expected_both_absent);
        EXPECT_EQ(overlap(nan_box, std::nullopt), expected_both_absent);
    }
}

TEST(CenterError, AbsentBoxes) {
    const MaybeBox box = Box{0, 0, 10, 10};
    EXPECT_EQ(ComputeCenterError(std::nullopt, box, kContinuous), std::nullopt);
    EXPECT_EQ(ComputeCenterError(std::nullopt, std::nullopt, kContinuous), std::nullopt);
    EXPECT_EQ(ComputeCenterError(box, std::nullopt, kContinuous), kInf);
    EXPECT_EQ(ComputeCenterError(box, Box{kNaN, 0, 1, 1}, kContinuous), kInf);
}

}  // namespace
}  // namespace rgbdbench::metrics
