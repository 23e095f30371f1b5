// TraX regions as docs/protocol.rst ("Region formats") and the reference library (region.c)
// define them, and the bounds rgbdbench takes of each.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "harness/trax/TraxMessage.h"
#include "harness/trax/TraxRegion.h"

namespace rgbdbench::trax {
namespace {

void ExpectBox(const std::optional<TraxBox>& box, double x, double y, double w, double h) {
    ASSERT_TRUE(box);
    EXPECT_EQ(box->x, x);
    EXPECT_EQ(box->y, y);
    EXPECT_EQ(box->w, w);
    EXPECT_EQ(box->h, h);
}

std::string ParseError(const std::string& text) {
    try {
        ParseTraxRegion(text);
    } catch (const TraxProtocolError& e) {
        return e.what();
    }
    return "";
}

TEST(TraxRegion, FourNumbersAreARectangle) {
    const TraxRegion r = ParseTraxRegion("10.5,20,30,40.25");
    EXPECT_EQ(r.kind, TraxRegionKind::kRectangle);
    ExpectBox(r.Bounds(), 10.5, 20, 30, 40.25);
    EXPECT_EQ(ParseTraxRegion("rect:1,2,3,4").kind, TraxRegionKind::kRectangle);
    EXPECT_EQ(FormatTraxRegion(r), "10.5,20,30,40.25");
}

TEST(TraxRegion, APolygonGivesItsAxisAlignedBounds) {
    // A diamond around (50, 40): bounds 40..60 x 30..50.
    const TraxRegion r = ParseTraxRegion("50,30,60,40,50,50,40,40");
    EXPECT_EQ(r.kind, TraxRegionKind::kPolygon);
    ExpectBox(r.Bounds(), 40, 30, 20, 20);
    ExpectBox(ParseTraxRegion(FormatTraxRegion(PolygonRegion({1.5, 2, 3, 4}))).Bounds(), 1.5, 2, 3,
              4);
}

TEST(TraxRegion, AMaskIsRunLengthsFromItsOffsetAndGivesTheBoundsOfItsForeground) {
    // 4x3 mask at (10, 20): rows 0000 / 0110 / 0100 -> runs 5 zeros, 2 ones, 2 zeros, 1 one.
    const TraxRegion r = ParseTraxRegion("mask:10,20,4,3,5,2,2,1");
    EXPECT_EQ(r.kind, TraxRegionKind::kMask);
    EXPECT_EQ(r.mask, (std::vector<uint8_t>{0, 0, 0, 0, 0, 1, 1, 0, 0, 1, 0, 0}));
    ExpectBox(r.Bounds(), 11, 21, 2, 2);
    EXPECT_EQ(FormatTraxRegion(r), "mask:10,20,4,3,5,2,2,1");
    // Foreground in the top-left corner: the runs start with 0 zeros.
    const TraxRegion corner = ParseTraxRegion("mask:0,0,2,2,0,1");
    ExpectBox(corner.Bounds(), 0, 0, 1, 1);
    EXPECT_EQ(FormatTraxRegion(corner), "mask:0,0,2,2,0,1");
    EXPECT_FALSE(ParseTraxRegion("mask:0,0,2,2").Bounds()) << "no foreground: no box";
    // A box as a mask: the pixels whose centres are inside, and back.
    ExpectBox(MaskRegion({10.2, 5.6, 3.1, 2}).Bounds(), 10, 6, 3, 2);
}

TEST(TraxRegion, EmptySpecialAndNanRegionsHaveNoBox) {
    EXPECT_EQ(ParseTraxRegion("").kind, TraxRegionKind::kEmpty);
    EXPECT_FALSE(ParseTraxRegion("").Bounds());
    const TraxRegion special = ParseTraxRegion("0");
    EXPECT_EQ(special.kind, TraxRegionKind::kSpecial);
    EXPECT_EQ(ParseTraxRegion("-2").special_code, -2);
    EXPECT_FALSE(special.Bounds());
    EXPECT_EQ(ParseTraxRegion("nan,nan,nan,nan").kind, TraxRegionKind::kSpecial);
    EXPECT_FALSE(ParseTraxRegion("1,2,NaN,4").Bounds());
    EXPECT_FALSE(ParseTraxRegion("5,5,0,0").Bounds()) << "no area: absent";
    EXPECT_FALSE(ParseTraxRegion("5,5,-3,4").Bounds());
    EXPECT_FALSE(ParseTraxRegion("1,1,1,1,1,1").Bounds()) << "a degenerate polygon";
}

TEST(TraxRegion, TextThatIsNoRegionIsAProtocolError) {
    EXPECT_NE(ParseError("1,2,3").find("3 numbers fit no region format"), std::string::npos);
    EXPECT_NE(ParseError("1,2,3,4,5").find("5 numbers"), std::string::npos);
    EXPECT_NE(ParseError("1,2,x,4").find("'x' is not a number"), std::string::npos);
    EXPECT_NE(ParseError("1,,3,4").find("'' is not a number"), std::string::npos);
    EXPECT_NE(ParseError("circle:1,2,3").find("unknown region type 'circle'"), std::string::npos);
    EXPECT_NE(ParseError("mask:0,0,2,2,5").find("overflow"), std::string::npos);
    EXPECT_NE(ParseError("mask:0,0,2,2,-1,2").find("overflow"), std::string::npos);
    EXPECT_NE(ParseError("mask:0,0,2.5,2,1").find("whole number"), std::string::npos);
    EXPECT_NE(ParseError("rect:1,2,3,4,5,6").find("a rectangle is 4 numbers"), std::string::npos);
}

TEST(TraxRegion, NumbersAreWrittenExactly) {
    std::mt19937_64 random(7);
    std::uniform_real_distribution<double> any(-1e4, 1e4);
    for (int i = 0; i < 1000; ++i) {
        const TraxBox box{any(random), any(random), std::fabs(any(random)) + 1e-9,
                          std::fabs(any(random)) + 1e-9};
        const std::optional<TraxBox> back =
            ParseTraxRegion(FormatTraxRegion(RectangleRegion(box))).Bounds();
        ASSERT_TRUE(back);
        EXPECT_EQ(back->x, box.x);
        EXPECT_EQ(back->y, box.y);
        EXPECT_EQ(back->w, box.w);
        EXPECT_EQ(back->h, box.h);
    }
    EXPECT_EQ(ExactNumber(0.1), "0.1");
    EXPECT_EQ(ExactNumber(12), "12");
    EXPECT_EQ(ExactNumber(std::nan("")), "nan");
}

TEST(TraxRegion, FormatListsAreRead) {
    EXPECT_EQ(ParseTraxRegionFormats("rectangle;polygon;"),
              (std::vector<TraxRegionKind>{TraxRegionKind::kRectangle, TraxRegionKind::kPolygon}));
    EXPECT_EQ(ParseTraxRegionFormats("mask"), (std::vector<TraxRegionKind>{TraxRegionKind::kMask}));
    EXPECT_TRUE(ParseTraxRegionFormats("").empty());
    EXPECT_THROW(ParseTraxRegionFormats("rectangle;ellipse;"), TraxProtocolError);
}

}  // namespace
}  // namespace rgbdbench::trax
