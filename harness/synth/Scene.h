// What is in front of the camera in one frame: posed meshes with object ids, the camera and the
// light. Frames are built by the suite's scripts and drawn by RenderScene.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "harness/synth/Mesh.h"

namespace rgbdbench::synth {

// Pinhole camera; pixel (u, v) has its centre at integer coordinates (OpenCV convention):
// u = fx * x / z + cx, v = fy * y / z + cy, camera x right, y down, z forward.
struct PinholeCamera {
    double fx = 575.8157496, fy = 575.8157496, cx = 319.5, cy = 239.5;
    int width_px = 640, height_px = 480;
    Eigen::Isometry3d camera_from_world = Eigen::Isometry3d::Identity();
};

// Directional light plus ambient; Lambertian: albedo * (ambient + diffuse * max(0, n.l)).
struct Lighting {
    Eigen::Vector3d direction_to_light{-0.3, -1.0, -0.6};  // world frame, normalised when used
    double diffuse = 0.75;
    double ambient = 0.35;
    Eigen::Vector3d color{1.0, 0.98, 0.94};  // light colour (linear RGB)
};

struct SceneObject {
    MeshPtr mesh;
    Eigen::Isometry3d world_from_object = Eigen::Isometry3d::Identity();
    uint8_t id = 0;  // 0 = background (walls, floor); the target has its own id
};

struct FrameScene {
    PinholeCamera camera;
    Lighting lighting;
    std::vector<SceneObject> objects;
};

}  // namespace rgbdbench::synth
