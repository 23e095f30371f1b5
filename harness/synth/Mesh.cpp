#include "harness/synth/Mesh.h"

#include <Eigen/Geometry>
#include <cmath>
#include <string>

#include "harness/common/Error.h"

namespace rgbdbench::synth {

void CheckMesh(const Mesh& mesh, const std::string& what) {
    const size_t n = mesh.positions.size();
    if (mesh.normals.size() != n || mesh.uvs.size() != n || mesh.colors.size() != n)
        throw harness::Error(what + ": per-vertex arrays of different sizes");
    if (mesh.materials.empty()) throw harness::Error(what + ": no material");
    for (size_t i = 0; i < n; ++i)
        if (std::abs(mesh.normals[i].norm() - 1.0f) > 1e-3f)
            throw harness::Error(what + ": normal " + std::to_string(i) + " is not unit");
    for (size_t t = 0; t < mesh.triangles.size(); ++t) {
        const Triangle& tri = mesh.triangles[t];
        for (int v : tri.vertices)
            if (v < 0 || static_cast<size_t>(v) >= n)
                throw harness::Error(what + ": triangle " + std::to_string(t) +
                                     " has vertex index " + std::to_string(v) + " out of range");
        if (tri.material < 0 || static_cast<size_t>(tri.material) >= mesh.materials.size())
            throw harness::Error(what + ": triangle " + std::to_string(t) +
                                 " has no such material");
    }
}

void ComputeVertexNormals(Mesh& mesh) {
    std::vector<Eigen::Vector3f> sums(mesh.positions.size(), Eigen::Vector3f::Zero());
    for (const Triangle& t : mesh.triangles) {
        const Eigen::Vector3f& a = mesh.positions[t.vertices[0]];
        const Eigen::Vector3f& b = mesh.positions[t.vertices[1]];
        const Eigen::Vector3f& c = mesh.positions[t.vertices[2]];
        const Eigen::Vector3f area_normal = (b - a).cross(c - a);  // length = 2 x area
        for (int v : t.vertices) sums[v] += area_normal;
    }
    mesh.normals.resize(mesh.positions.size());
    for (size_t i = 0; i < sums.size(); ++i)
        mesh.normals[i] = sums[i].norm() > 0 ? sums[i].normalized() : Eigen::Vector3f::UnitZ();
}

void AppendMesh(Mesh& into, const Mesh& part, const Eigen::Isometry3f& into_from_part) {
    const int vertex_offset = static_cast<int>(into.positions.size());
    const int material_offset = static_cast<int>(into.materials.size());
    for (size_t i = 0; i < part.positions.size(); ++i)
        into.AddVertex(into_from_part * part.positions[i],
                       into_from_part.linear() * part.normals[i], part.uvs[i], part.colors[i]);
    for (Triangle t : part.triangles) {
        for (int& v : t.vertices) v += vertex_offset;
        t.material += material_offset;
        into.triangles.push_back(t);
    }
    into.materials.insert(into.materials.end(), part.materials.begin(), part.materials.end());
}

}  // namespace rgbdbench::synth
