// The PLY export: a header that names every property, one line per surfel, parent folders made.
#include "preimage/PlyExport.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace rgbdbench::preimage {
namespace {

TEST(PlyExport, WritesEverySurfelWithItsProperties) {
    SurfelModel model;
    for (int i = 0; i < 3; ++i) {
        Surfel s;
        s.position = Eigen::Vector3f(0.1f * i, -0.2f, 0.5f);
        s.normal = Eigen::Vector3f(0, 0, -1);
        s.color = Eigen::Vector3f(10.0f * i, 300.0f, -5.0f);  // clamped to a byte
        s.radius_m = 0.002f;
        s.confidence = 1.5f + i;
        model.surfels.push_back(s);
    }
    const auto dir = std::filesystem::temp_directory_path() / "rgbdbench_ply_export_test";
    std::filesystem::remove_all(dir);
    const std::string path = (dir / "nested" / "model.ply").string();
    WriteSurfelPly(path, model);
    std::ifstream in(path);
    ASSERT_TRUE(in.good());
    std::string line;
    std::getline(in, line);
    EXPECT_EQ(line, "ply");
    int properties = 0, vertices = -1;
    while (std::getline(in, line) && line != "end_header") {
        if (line.rfind("property", 0) == 0) ++properties;
        if (line.rfind("element vertex ", 0) == 0) vertices = std::stoi(line.substr(15));
    }
    EXPECT_EQ(properties, 11);
    EXPECT_EQ(vertices, 3);
    std::vector<std::string> rows;
    while (std::getline(in, line)) rows.push_back(line);
    ASSERT_EQ(rows.size(), 3u);
    std::istringstream row(rows[2]);
    float x, y, z, nx, ny, nz, radius, confidence;
    int r, g, b;
    row >> x >> y >> z >> nx >> ny >> nz >> r >> g >> b >> radius >> confidence;
    EXPECT_FLOAT_EQ(x, 0.2f);
    EXPECT_FLOAT_EQ(nz, -1.0f);
    EXPECT_EQ(r, 20);
    EXPECT_EQ(g, 255);
    EXPECT_EQ(b, 0);
    EXPECT_FLOAT_EQ(confidence, 3.5f);
    std::filesystem::remove_all(dir);
}

TEST(PlyExport, NamesThePathItCannotWrite) {
    try {
        WriteSurfelPly("/proc/rgbdbench-cannot-write/model.ply", SurfelModel{});
        FAIL() << "no error";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("/proc/rgbdbench-cannot-write"), std::string::npos);
    }
}

}  // namespace
}  // namespace rgbdbench::preimage
