#include <gtest/gtest.h>

#include <cstring>
#include <fstream>

#include "TestData.h"
#include "harness/common/Error.h"
#include "harness/synth/PlyMesh.h"

namespace rgbdbench::synth {
namespace {

// A unit square (one quad, split into two triangles) with vertex colours.
const float kXyz[4][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
const unsigned char kRgb[4][3] = {{255, 0, 0}, {0, 255, 0}, {0, 0, 255}, {255, 255, 255}};

void ExpectSquare(const Mesh& mesh) {
    ASSERT_EQ(mesh.positions.size(), 4u);
    ASSERT_EQ(mesh.triangles.size(), 2u);
    EXPECT_EQ(mesh.positions[2], Eigen::Vector3f(1, 1, 0));
    EXPECT_EQ(mesh.triangles[1].vertices, (std::array<int, 3>{0, 2, 3}));
    EXPECT_NEAR(mesh.colors[1].y(), 1.0f, 1e-6);
    EXPECT_NEAR(mesh.colors[1].x(), 0.0f, 1e-6);
    EXPECT_NEAR(std::abs(mesh.normals[0].z()), 1.0f, 1e-6);  // computed from the face
}

TEST(PlyMesh, ReadsAsciiWithColorsAndQuads) {
    testing::TemporaryFolder tmp("ply");
    std::string text =
        "ply\nformat ascii 1.0\ncomment tiny\nelement vertex 4\nproperty float x\n"
        "property float y\nproperty float z\nproperty uchar red\nproperty uchar green\n"
        "property uchar blue\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
    for (int i = 0; i < 4; ++i)
        text += std::to_string(kXyz[i][0]) + " " + std::to_string(kXyz[i][1]) + " " +
                std::to_string(kXyz[i][2]) + " " + std::to_string(kRgb[i][0]) + " " +
                std::to_string(kRgb[i][1]) + " " + std::to_string(kRgb[i][2]) + "\n";
    text += "4 0 1 2 3\n";
    testing::WriteText(tmp.Path() / "square.ply", text);
    ExpectSquare(ReadPlyMesh(tmp.Path() / "square.ply"));
}

TEST(PlyMesh, ReadsBinaryLittleEndianAndSkipsUnknownProperties) {
    testing::TemporaryFolder tmp("ply");
    std::string data = "ply\nformat binary_little_endian 1.0\nelement vertex 4\nproperty float x\n"
                       "property float y\nproperty float z\nproperty double confidence\n"
                       "property uchar red\nproperty uchar green\nproperty uchar blue\n"
                       "element face 1\nproperty list uchar int vertex_indices\nend_header\n";
    auto put = [&](const void* p, size_t n) { data.append(static_cast<const char*>(p), n); };
    for (int i = 0; i < 4; ++i) {
        put(kXyz[i], 12);
        const double confidence = 0.5;
        put(&confidence, 8);
        put(kRgb[i], 3);
    }
    const unsigned char count = 4;
    const int indices[4] = {0, 1, 2, 3};
    put(&count, 1);
    put(indices, 16);
    testing::WriteText(tmp.Path() / "square.ply", data);
    ExpectSquare(ReadPlyMesh(tmp.Path() / "square.ply"));
}

TEST(PlyMesh, ErrorsNameTheFile) {
    testing::TemporaryFolder tmp("ply");
    testing::WriteText(tmp.Path() / "big.ply", "ply\nformat binary_big_endian 1.0\nend_header\n");
    try {
        ReadPlyMesh(tmp.Path() / "big.ply");
        FAIL() << "no error";
    } catch (const harness::Error& e) {
        EXPECT_NE(std::string(e.what()).find("big.ply:2"), std::string::npos) << e.what();
    }
    testing::WriteText(
        tmp.Path() / "short.ply",
        "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\n"
        "property float z\nend_header\n0 0 0\n");
    EXPECT_THROW(ReadPlyMesh(tmp.Path() / "short.ply"), harness::Error);
    testing::WriteText(
        tmp.Path() / "bad_index.ply",
        "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
        "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
        "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 5\n");
    EXPECT_THROW(ReadPlyMesh(tmp.Path() / "bad_index.ply"), harness::Error);
}

}  // namespace
}  // namespace rgbdbench::synth
