// A triangle mesh in its object frame (metres), with per-vertex normals, texture coordinates and
// colours, and one material per triangle. What the rasteriser draws; built by Primitives or
// read by ReadPlyMesh.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <memory>
#include <opencv2/core.hpp>
#include <vector>

namespace rgbdbench::synth {

// Albedo = texture(u, v) * colour (texture empty: colour * vertex colour). Texture is CV_8UC3 in
// R,G,B order, sampled bilinearly with wrap-around.
struct Material {
    cv::Mat texture;
    Eigen::Vector3f color{1.0f, 1.0f, 1.0f};  // linear RGB in [0, 1]
};

struct Triangle {
    std::array<int, 3> vertices;
    int material = 0;
};

// Invariant (CheckMesh): normals, uvs and colors have positions.size() entries, normals are unit,
// every triangle's vertices and material index are in range.
struct Mesh {
    std::vector<Eigen::Vector3f> positions;  // object frame, metres
    std::vector<Eigen::Vector3f> normals;    // unit, object frame
    std::vector<Eigen::Vector2f> uvs;        // texture coordinates
    std::vector<Eigen::Vector3f> colors;     // linear RGB in [0, 1]
    std::vector<Triangle> triangles;
    std::vector<Material> materials;

    int AddVertex(const Eigen::Vector3f& p, const Eigen::Vector3f& n, const Eigen::Vector2f& uv,
                  const Eigen::Vector3f& color = Eigen::Vector3f::Ones()) {
        positions.push_back(p);
        normals.push_back(n.normalized());
        uvs.push_back(uv);
        colors.push_back(color);
        return static_cast<int>(positions.size()) - 1;
    }
};

// Throws harness::Error naming `what` when the invariant above does not hold.
void CheckMesh(const Mesh& mesh, const std::string& what);

// Replaces normals with area-weighted vertex normals of the triangles (for meshes without any).
void ComputeVertexNormals(Mesh& mesh);

// Adds part, placed at into_from_part, to into (its vertices, triangles and materials), so that
// objects made of several primitives are one mesh with one object frame.
void AppendMesh(Mesh& into, const Mesh& part, const Eigen::Isometry3f& into_from_part);

using MeshPtr = std::shared_ptr<const Mesh>;

}  // namespace rgbdbench::synth
