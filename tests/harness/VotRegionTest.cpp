// VOT region lines (vot/region/io.py parse_region), the forms the toolkit writes and reads.
#include "harness/dataset/VotRegion.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "harness/common/Error.h"

namespace rgbdbench::harness {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

void ExpectBox(const metrics::MaybeBox& box, double x, double y, double w, double h) {
    ASSERT_TRUE(box.has_value());
    EXPECT_DOUBLE_EQ(box->x, x);
    EXPECT_DOUBLE_EQ(box->y, y);
    EXPECT_DOUBLE_EQ(box->w, w);
    EXPECT_DOUBLE_EQ(box->h, h);
}

TEST(VotRegion, Rectangle) {
    const VotRegion r = ParseVotRegion("105.5,40.25,30,20\r\n", "gt:1");
    EXPECT_EQ(r.kind, VotRegion::Kind::kRectangle);
    ExpectBox(r.box, 105.5, 40.25, 30, 20);
    ExpectBox(ParseVotRegion("1 2 3 4", "gt:1").box, 1, 2, 3, 4);  // no commas: spaces
}

TEST(VotRegion, AbsentForms) {
    EXPECT_FALSE(ParseVotRegion("nan,nan,nan,nan", "gt:1").box);
    EXPECT_FALSE(ParseVotRegion("NaN,NaN,NaN,NaN", "gt:1").box);
    EXPECT_FALSE(ParseVotRegion("0,0,0,0", "gt:1").box);  // the toolkit's empty rectangle
    const VotRegion special = ParseVotRegion("1", "gt:1");
    EXPECT_EQ(special.kind, VotRegion::Kind::kSpecial);
    EXPECT_EQ(special.code, 1);
    EXPECT_FALSE(special.box);
    EXPECT_FALSE(ParseVotRegion("1,2,nan,4,5,6", "gt:1").box);
    EXPECT_FALSE(ParseVotRegion("m0,0,4,4,16", "gt:1").box);  // a mask without a set pixel
}

TEST(VotRegion, PolygonBounds) {
    // A rotated square: bounds 10..30 x 5..25.
    const VotRegion r = ParseVotRegion("20,5,30,15,20,25,10,15", "gt:7");
    EXPECT_EQ(r.kind, VotRegion::Kind::kPolygon);
    ExpectBox(r.box, 10, 5, 20, 20);
}

TEST(VotRegion, MaskBounds) {
    // 5 x 4 mask at (100, 50): runs 6 zeros, 2 ones (row 1, columns 1-2), 5 zeros, 3 ones (row 2
    // column 3 to row 3 column 0: a run that wraps), 4 zeros.
    const VotRegion r = ParseVotRegion("m100,50,5,4,6,2,5,3,4", "gt:3");
    EXPECT_EQ(r.kind, VotRegion::Kind::kMask);
    ExpectBox(r.box, 100, 51, 5, 3);
    // One run: row 0, columns 2-3 -> (102, 50, 2, 1).
    ExpectBox(ParseVotRegion("m100,50,5,4,2,2,16", "gt:3").box, 102, 50, 2, 1);
}

TEST(VotRegion, ErrorsNameTheLine) {
    EXPECT_THAT([] { ParseVotRegion("", "gt.txt:9"); },
                ThrowsMessage<Error>(HasSubstr("gt.txt:9: empty line")));
    EXPECT_THAT([] { ParseVotRegion("1,2,x,4", "gt.txt:9"); },
                ThrowsMessage<Error>(HasSubstr("gt.txt:9: value 3 is not a number: 'x'")));
    EXPECT_THAT([] { ParseVotRegion("1,2", "gt.txt:9"); },
                ThrowsMessage<Error>(HasSubstr("a point")));
    EXPECT_THAT([] { ParseVotRegion("1,2,3,4,5", "gt.txt:9"); },
                ThrowsMessage<Error>(HasSubstr("5 values")));
    EXPECT_THAT([] { ParseVotRegion("1,2,inf,4", "gt.txt:9"); },
                ThrowsMessage<Error>(HasSubstr("infinite")));
    EXPECT_THAT([] { ParseVotRegion("m0,0,2,2,1,9", "gt.txt:9"); },
                ThrowsMessage<Error>(HasSubstr("cover more than its 2x2 pixels")));
    EXPECT_THAT([] { ParseVotRegion("m0,0,2,2,-1,2", "gt.txt:9"); },
                ThrowsMessage<Error>(HasSubstr("negative")));
    // Width times height would overflow a 64-bit count (undefined behaviour, then a wrong
    // bound check): refused by name instead.
    EXPECT_THAT([] { ParseVotRegion("m0,0,1000000000000,1000000000000,0,5", "gt.txt:9"); },
                ThrowsMessage<Error>(HasSubstr("gt.txt:9: a 1000000000000x1000000000000 mask is "
                                               "too large")));
    const auto huge = [] { VotMaskBounds(0, 0, 4000000000LL, 4000000000LL, {0, 5}, "mask.bin"); };
    EXPECT_THAT(huge, ThrowsMessage<Error>(HasSubstr("mask.bin: a 4000000000x4000000000 mask")));
    // A run near the largest long long: refused as an overrun, not summed past it.
    const auto long_run = [] { VotMaskBounds(0, 0, 1000, 1000, {5, 9223372036854775800LL}, "m"); };
    EXPECT_THAT(long_run, ThrowsMessage<Error>(HasSubstr("m: mask runs cover more than its")));
    EXPECT_THAT([] { ParseVotRegion("0.5", "gt.txt:9"); },
                ThrowsMessage<Error>(HasSubstr("special code")));
}

TEST(VotRegion, FormattedRectanglesReadBackExactly) {
    const metrics::Box box{0.1, 1.0 / 3.0, 123.456789012345, 2e-7};
    EXPECT_EQ(FormatVotRectangle(box), "0.1,0.3333333333333333,123.456789012345,2e-07");
    const metrics::MaybeBox back = ParseVotRegion(FormatVotRectangle(box), "x").box;
    ASSERT_TRUE(back);
    EXPECT_EQ(back->y, box.y);
    EXPECT_EQ(back->w, box.w);
    EXPECT_EQ(FormatVotRectangle(std::nullopt), "nan,nan,nan,nan");
}

}  // namespace
}  // namespace rgbdbench::harness
