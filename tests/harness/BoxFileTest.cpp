#include <gtest/gtest.h>

#include "TestData.h"
#include "harness/common/Error.h"
#include "harness/dataset/BoxFile.h"

namespace rgbdbench::harness {
namespace {

using testing::TemporaryFolder;
using testing::WriteText;

std::string ErrorOf(const std::string& text, BoxFileOptions options = {}) {
    TemporaryFolder dir("boxfile");
    WriteText(dir.Path() / "gt.txt", text);
    try {
        ReadBoxFile(dir.Path() / "gt.txt", options);
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

TEST(BoxFile, ReadsCommaTabSpaceCrlfAndNan) {
    TemporaryFolder dir("boxfile");
    WriteText(dir.Path() / "gt.txt",
              "1,2,3,4\r\n5\t6\t7\t8\n9 10 11 12\nNaN,NaN,NaN,NaN\n1.5, 2.5, 3, 4,\n");
    const auto boxes = ReadBoxFile(dir.Path() / "gt.txt");
    ASSERT_EQ(boxes.size(), 5u);
    EXPECT_DOUBLE_EQ(boxes[0]->x, 1);
    EXPECT_DOUBLE_EQ(boxes[0]->h, 4);
    EXPECT_DOUBLE_EQ(boxes[1]->y, 6);
    EXPECT_DOUBLE_EQ(boxes[2]->w, 11);
    EXPECT_FALSE(boxes[3].has_value());
    EXPECT_DOUBLE_EQ(boxes[4]->x, 1.5);
    EXPECT_DOUBLE_EQ(boxes[4]->w, 3);
}

TEST(BoxFile, ConvertsCornersAndIgnoresExtraColumns) {
    TemporaryFolder dir("boxfile");
    WriteText(dir.Path() / "r.txt", "10,20,40,60,1\n");
    BoxFileOptions corners;
    corners.format = BoxFormat::kX1Y1X2Y2;
    const auto boxes = ReadBoxFile(dir.Path() / "r.txt", corners);
    EXPECT_DOUBLE_EQ(boxes[0]->w, 30);
    EXPECT_DOUBLE_EQ(boxes[0]->h, 40);
}

TEST(BoxFile, ZeroRowsAreAbsentOnlyWhenAsked) {
    TemporaryFolder dir("boxfile");
    WriteText(dir.Path() / "r.txt", "0,0,0,0\n");
    EXPECT_TRUE(ReadBoxFile(dir.Path() / "r.txt")[0].has_value());
    BoxFileOptions zero_absent;
    zero_absent.zero_box_is_absent = true;
    EXPECT_FALSE(ReadBoxFile(dir.Path() / "r.txt", zero_absent)[0].has_value());
}

TEST(BoxFile, MalformedLinesNameFileAndLine) {
    EXPECT_NE(ErrorOf("1,2,3,4\n1,2,3\n").find("gt.txt:2: expected 4 numbers"), std::string::npos);
    EXPECT_NE(ErrorOf("1,2,3,4\n1,2,x,4\n").find("gt.txt:2: column 3 is not a number: 'x'"),
              std::string::npos);
    EXPECT_NE(ErrorOf("1,2,-3,4\n").find("gt.txt:1: negative box size"), std::string::npos);
    EXPECT_NE(ErrorOf("1,2,3,4\n\n1,2,3,4\n").find("gt.txt:2: empty line"), std::string::npos);
    EXPECT_NE(ErrorOf("1,NaN,3,4\n").find("some but not all"), std::string::npos);
    EXPECT_NE(ErrorOf("").find("no boxes"), std::string::npos);
    EXPECT_NE(
        ErrorOf("1,2,3,4,5\n", BoxFileOptions{BoxFormat::kXYWH, false, false}).find("found 5"),
        std::string::npos);
    EXPECT_NE(ErrorOf("1,,3,4\n").find("column 2 is empty"), std::string::npos);
}

TEST(BoxFile, TrailingBlankLinesAreFine) {
    TemporaryFolder dir("boxfile");
    WriteText(dir.Path() / "gt.txt", "1,2,3,4\n\n\r\n");
    EXPECT_EQ(ReadBoxFile(dir.Path() / "gt.txt").size(), 1u);
}

TEST(BoxFile, MissingFileIsAnError) { EXPECT_THROW(ReadBoxFile("/nonexistent/gt.txt"), Error); }

}  // namespace
}  // namespace rgbdbench::harness
