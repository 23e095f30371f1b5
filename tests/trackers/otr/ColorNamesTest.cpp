// Colour names from the shared table (skipped without ../shared/data/colornames/w2crs.txt).
#include "core/ColorNames.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace rgbdbench::otr {
namespace {

std::string TablePath() { return std::string(RGBDBENCH_SHARED_DATA_DIR) + "/colornames/w2crs.txt"; }

TEST(ColorNames, CellAverageOfAUniformPatchIsTheTableRow) {
    if (!std::filesystem::exists(TablePath()))
        GTEST_SKIP() << "colour-names table not found at " << TablePath()
                     << " (set RGBDBENCH_SHARED_DATA_DIR)";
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
