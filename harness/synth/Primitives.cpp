#include "harness/synth/Primitives.h"

#include <cmath>

namespace rgbdbench::synth {

namespace {

constexpr float kPi = 3.14159265358979f;

// A grid of quads spanning origin + s*u_axis + t*v_axis for s, t in [0, 1].
void AddGrid(Mesh& mesh, const Eigen::Vector3f& origin, const Eigen::Vector3f& u_axis,
             const Eigen::Vector3f& v_axis, const Eigen::Vector3f& normal, int material, int cells,
             float repeats) {
    const int first = static_cast<int>(mesh.positions.size());
    for (int j = 0; j <= cells; ++j)
        for (int i = 0; i <= cells; ++i) {
            const float s = static_cast<float>(i) / cells, t = static_cast<float>(j) / cells;
            mesh.AddVertex(origin + s * u_axis + t * v_axis, normal,
                           Eigen::Vector2f(s * repeats, t * repeats));
        }
    for (int j = 0; j < cells; ++j)
        for (int i = 0; i < cells; ++i) {
            const int a = first + j * (cells + 1) + i, b = a + 1, c = a + cells + 1, d = c + 1;
            mesh.triangles.push_back({{a, b, d}, material});
            mesh.triangles.push_back({{a, d, c}, material});
        }
}

}  // namespace

Mesh MakeBox(const Eigen::Vector3f& size_m, const std::array<Material, 6>& materials,
             int subdivisions) {
    Mesh mesh;
    mesh.materials.assign(materials.begin(), materials.end());
    const Eigen::Vector3f h = size_m / 2;
    const float x = h.x(), y = h.y(), z = h.z();
    using V = Eigen::Vector3f;
    // Each face seen from outside: u to the viewer's right, v downwards (y is down).
    AddGrid(mesh, V(x, -y, -z), V(0, 0, 2 * z), V(0, 2 * y, 0), V(1, 0, 0), 0, subdivisions, 1);
    AddGrid(mesh, V(-x, -y, z), V(0, 0, -2 * z), V(0, 2 * y, 0), V(-1, 0, 0), 1, subdivisions, 1);
    AddGrid(mesh, V(-x, y, -z), V(2 * x, 0, 0), V(0, 0, 2 * z), V(0, 1, 0), 2, subdivisions, 1);
    AddGrid(mesh, V(-x, -y, z), V(2 * x, 0, 0), V(0, 0, -2 * z), V(0, -1, 0), 3, subdivisions, 1);
    AddGrid(mesh, V(x, -y, z), V(-2 * x, 0, 0), V(0, 2 * y, 0), V(0, 0, 1), 4, subdivisions, 1);
    AddGrid(mesh, V(-x, -y, -z), V(2 * x, 0, 0), V(0, 2 * y, 0), V(0, 0, -1), 5, subdivisions, 1);
    return mesh;
}

Mesh MakeCylinder(float radius_m, float height_m, const Material& side, const Material& caps,
                  int segments) {
    Mesh mesh;
    mesh.materials = {side, caps};
    const float h = height_m / 2;
    for (int i = 0; i <= segments; ++i) {
        const float a = 2 * kPi * i / segments;
        const Eigen::Vector3f n(std::sin(a), 0, -std::cos(a));  // u = 0 faces -z (the camera)
        const float u = static_cast<float>(i) / segments;
        mesh.AddVertex(Eigen::Vector3f(radius_m * n.x(), -h, radius_m * n.z()), n, {u, 0});
        mesh.AddVertex(Eigen::Vector3f(radius_m * n.x(), h, radius_m * n.z()), n, {u, 1});
    }
    for (int i = 0; i < segments; ++i) {
        const int a = 2 * i, b = a + 1, c = a + 2, d = a + 3;
        mesh.triangles.push_back({{a, c, d}, 0});
        mesh.triangles.push_back({{a, d, b}, 0});
    }
    for (int cap = 0; cap < 2; ++cap) {
        const float y = cap == 0 ? -h : h;
        const Eigen::Vector3f n(0, cap == 0 ? -1.0f : 1.0f, 0);
        const int centre = mesh.AddVertex(Eigen::Vector3f(0, y, 0), n, {0.5f, 0.5f});
        const int ring = static_cast<int>(mesh.positions.size());
        for (int i = 0; i <= segments; ++i) {
            const float a = 2 * kPi * i / segments;
            mesh.AddVertex(Eigen::Vector3f(radius_m * std::sin(a), y, -radius_m * std::cos(a)), n,
                           {0.5f + 0.5f * std::sin(a), 0.5f - 0.5f * std::cos(a)});
        }
        for (int i = 0; i < segments; ++i)
            mesh.triangles.push_back({{centre, ring + i, ring + i + 1}, 1});
    }
    return mesh;
}

Mesh MakeSphere(float radius_m, const Material& material, int segments) {
    Mesh mesh;
    mesh.materials = {material};
    const int rings = segments / 2;
    for (int j = 0; j <= rings; ++j) {
        const float polar = kPi * j / rings;
        for (int i = 0; i <= segments; ++i) {
            const float a = 2 * kPi * i / segments;
            const Eigen::Vector3f n(std::sin(polar) * std::sin(a), -std::cos(polar),
                                    -std::sin(polar) * std::cos(a));
            mesh.AddVertex(radius_m * n, n,
                           {static_cast<float>(i) / segments, static_cast<float>(j) / rings});
        }
    }
    for (int j = 0; j < rings; ++j)
        for (int i = 0; i < segments; ++i) {
            const int a = j * (segments + 1) + i, b = a + 1, c = a + segments + 1, d = c + 1;
            mesh.triangles.push_back({{a, b, d}, 0});
            mesh.triangles.push_back({{a, d, c}, 0});
        }
    return mesh;
}

Mesh MakeRectangle(const Eigen::Vector2f& size_m, const Material& material, int cells,
                   float repeats) {
    Mesh mesh;
    mesh.materials = {material};
    AddGrid(mesh, Eigen::Vector3f(-size_m.x() / 2, -size_m.y() / 2, 0),
            Eigen::Vector3f(size_m.x(), 0, 0), Eigen::Vector3f(0, size_m.y(), 0),
            Eigen::Vector3f(0, 0, -1), 0, cells, repeats);
    return mesh;
}

}  // namespace rgbdbench::synth
