// The target's 3D model: surfels (oriented discs) in object coordinates and the pose that puts
// them in front of the camera. Only the target is reconstructed, never the scene, which is what
// keeps the pre-image on the CPU within a few milliseconds.
//
// Why not PCL's pcl::PointSurfel: it holds exactly these fields, but libpcl-dev pulls about 300
// Debian packages (VTK, Qt, Boost) into every build, and we use none of PCL's algorithms; a
// vector of a small struct with Eigen does everything we need.
#pragma once

#include <Eigen/Geometry>
#include <vector>

namespace rgbdbench::preimage {

// Invariant: normal is unit length, radius_m > 0, confidence > 0.
struct Surfel {
    Eigen::Vector3f position = Eigen::Vector3f::Zero();  // object frame, metres
    Eigen::Vector3f normal = Eigen::Vector3f::UnitZ();   // object frame, unit
    Eigen::Vector3f color = Eigen::Vector3f::Zero();     // R, G, B in [0, 255]
    float radius_m = 0;
    float confidence = 0;  // sum of the fusion weights of its observations
    int last_update_frame = 0;
    int misses = 0;  // consecutive fitted frames that contradicted it (ModelPruning.h)
};

struct SurfelModel {
    std::vector<Surfel> surfels;
    // Maps object coordinates to the camera frame of the latest frame.
    Eigen::Isometry3f camera_from_object = Eigen::Isometry3f::Identity();

    bool Empty() const { return surfels.empty(); }
    // Throws std::logic_error naming the first surfel that breaks the invariant (tests).
    void CheckInvariant() const;
};

// Normal of a surfel in the camera frame: normals rotate with R only (a translation would
// corrupt them; docs/otr.md, "The paper's, and ours").
inline Eigen::Vector3f RotateNormal(const Eigen::Isometry3f& pose, const Eigen::Vector3f& n) {
    return pose.linear() * n;
}

}  // namespace rgbdbench::preimage
