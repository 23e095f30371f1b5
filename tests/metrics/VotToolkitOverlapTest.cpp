// The VOT toolkit's overlap (vot/region/raster.py), values worked out by hand from its code.
#include "metrics/VotToolkitOverlap.h"

#include <gtest/gtest.h>

#include <cmath>

namespace rgbdbench::metrics {
namespace {

constexpr ImageSize kImage{100, 100};

TEST(VotToolkitOverlap, CountsWholePixels) {
    // Pixels 10..29 and 20..39 in both axes: 10 x 10 shared of 400 + 400 - 100.
    EXPECT_DOUBLE_EQ(ComputeVotToolkitOverlap(Box{10, 10, 20, 20}, Box{20, 20, 20, 20}, kImage),
                     100.0 / 700.0);
}

TEST(VotToolkitOverlap, RoundsHalfToEvenInFloat32) {
    // np.round(10.5) = 10: the boxes become identical.
    EXPECT_DOUBLE_EQ(ComputeVotToolkitOverlap(Box{10, 10, 20, 20}, Box{10.5, 10.5, 20, 20}, kImage),
                     1.0);
    // np.round(11.5) = 12: columns 12..31 against 10..29, 18 x 18 shared.
    EXPECT_DOUBLE_EQ(ComputeVotToolkitOverlap(Box{10, 10, 20, 20}, Box{11.5, 11.5, 20, 20}, kImage),
                     324.0 / 476.0);
    // 2.5000001 is 2.5 in float32, which rounds to 2 (in double it would round to 3).
    EXPECT_DOUBLE_EQ(ComputeVotToolkitOverlap(Box{2, 0, 10, 10}, Box{2.5000001, 0, 10, 10}, kImage),
                     1.0);
}

TEST(VotToolkitOverlap, IsBoundedByTheImage) {
    // Pixels 90..109 and 95..114, clipped to 0..99: 100 and 25 pixels, 25 shared.
    EXPECT_DOUBLE_EQ(ComputeVotToolkitOverlap(Box{90, 90, 20, 20}, Box{95, 95, 20, 20}, kImage),
                     0.25);
    // Unbounded it would be 225 / 575; both boxes entirely outside the image: 0.
    EXPECT_DOUBLE_EQ(ComputeVotToolkitOverlap(Box{200, 200, 10, 10}, Box{205, 205, 10, 10}, kImage),
                     0.0);
}

TEST(VotToolkitOverlap, EmptyRegions) {
    const MaybeBox empty = std::nullopt;
    const MaybeBox nan_box = Box{std::nan(""), std::nan(""), std::nan(""), std::nan("")};
    EXPECT_DOUBLE_EQ(ComputeVotToolkitOverlap(empty, empty, kImage), 1.0);
    EXPECT_DOUBLE_EQ(ComputeVotToolkitOverlap(nan_box, empty, kImage), 1.0);
    EXPECT_DOUBLE_EQ(ComputeVotToolkitOverlap(Box{10, 10, 20, 20}, empty, kImage), 0.0);
    EXPECT_DOUBLE_EQ(ComputeVotToolkitOverlap(empty, Box{10, 10, 20, 20}, kImage), 0.0);
}

TEST(VotToolkitOverlap, DegenerateUnionCountsAsIdentical) {
    // The toolkit's union of bounds (0, 0, 0, 29) is degenerate: "two empty regions are
    // identical", although one of them is a box one pixel wide.
    EXPECT_DOUBLE_EQ(ComputeVotToolkitOverlap(Box{0, 10, 1, 20}, std::nullopt, kImage), 1.0);
    // The same box one pixel to the right: a real comparison, 0.
    EXPECT_DOUBLE_EQ(ComputeVotToolkitOverlap(Box{1, 10, 1, 20}, std::nullopt, kImage), 0.0);
}

}  // namespace
}  // namespace rgbdbench::metrics
