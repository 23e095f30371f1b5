// Colour names from the repository's table (data/colornames/w2crs.txt), read from the file and
// as compiled into the library.
#include "core/ColorNames.h"

#include <gtest/gtest.h>

#include <cstring>
#include <memory>

namespace rgbdbench::otr {
namespace {

std::string TablePath() { return std::string(RGBDBENCH_DATA_DIR) + "/colornames/w2crs.txt"; }

TEST(ColorNames, CellAverageOfAUniformPatchIsTheTableRow) {
    const ColorNamesTable table = ColorNamesTable::Load(TablePath());
    const cv::Mat patch(16, 12, CV_8UC3, cv::Scalar(200, 40, 90));  // R, G, B
    const auto maps = table.Compute(patch, 4);
    ASSERT_EQ(maps.size(), 10u);
    EXPECT_EQ(maps[0].size(), cv::Size(3, 4));
    const float* row = table.Row(200, 40, 90);
    for (int k = 0; k < 10; ++k) EXPECT_NEAR(maps[k].at<float>(2, 1), row[k], 1e-5f);
    // The first row of the file is black (R = G = B = 0).
    EXPECT_NEAR(table.Row(0, 0, 0)[0], 0.45975f, 1e-6f);
}

// The build compiled the same file in: every one of the 327680 numbers is bit-identical.
TEST(ColorNames, BuiltInTableIsTheRepositoryFile) {
    const ColorNamesTable file = ColorNamesTable::Load(TablePath());
    const std::shared_ptr<const ColorNamesTable> built_in = ColorNamesTable::Embedded();
    ASSERT_NE(built_in, nullptr);
    EXPECT_EQ(built_in, ColorNamesTable::Embedded());  // one instance per process
    int differing = 0;
    for (int b = 0; b < 256; b += 8)
        for (int g = 0; g < 256; g += 8)
            for (int r = 0; r < 256; r += 8)
                differing += std::memcmp(file.Row(r, g, b), built_in->Row(r, g, b),
                                         sizeof(float) * ColorNamesTable::kNames) != 0;
    EXPECT_EQ(differing, 0);
    // The last row, white (R = G = B = 248..255), as printed in the file.
    EXPECT_FLOAT_EQ(built_in->Row(255, 255, 255)[9], -0.34675f);
}

TEST(ColorNames, MissingFileIsAnErrorNamingIt) {
    try {
        ColorNamesTable::Load("/nonexistent/w2crs.txt");
        FAIL() << "no exception";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("/nonexistent/w2crs.txt"), std::string::npos);
    }
}

}  // namespace
}  // namespace rgbdbench::otr
