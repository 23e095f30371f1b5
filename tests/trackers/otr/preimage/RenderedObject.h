// Test scenes for the pre-image, drawn exactly by the benchmark's own renderer (harness/synth):
// one object at a known pose in front of a far wall, with noiseless depth and its true mask.
#pragma once

#include <rgbdbench/plugin_abi.h>
#include <Eigen/Geometry>
#include <opencv2/core.hpp>
#include <random>

#include "harness/synth/Mesh.h"
#include "preimage/PinholeCamera.h"

namespace rgbdbench::preimage::testing {

struct RenderedView {
    cv::Mat rgb;       // CV_8UC3 R,G,B
    cv::Mat depth_mm;  // CV_16UC1, rounded to the millimetre
    cv::Mat mask;      // CV_8U, 255 where the object is the nearest surface
};

// A 20 x 15 x 10 cm box with a different noise texture on each face.
synth::MeshPtr TexturedBox();
// A flat board (width_m x height_m, 4 mm thick, its faces along x and y) with a noise texture.
synth::MeshPtr TexturedBoard(float width_m, float height_m);
// The same board with two faces of one base colour: the -z one (towards the camera at yaw 0,
// which PoseAt's camera looks along +z at) is likeness x the +z one's noise pattern plus (1 -
// likeness) x another's. Turned round, it shows a view it never showed before, alike in part
// (a book's back cover).
synth::MeshPtr TwoFacedBoard(float width_m, float height_m, float likeness);
// ... of another base colour and noise seed (a lookalike of an object of that colour).
synth::MeshPtr TexturedBoard(float width_m, float height_m, const cv::Vec3b& base, int seed);
// A sphere of radius_m with a noise texture of base colour kSphereColour (R, G, B).
inline const cv::Vec3b kSphereColour(180, 120, 60);
synth::MeshPtr TexturedSphere(float radius_m);

// The camera the views are drawn with (640 x 480, f = 575.8 px).
PinholeCamera Camera();
cv::Size ImageSize();

// mesh at camera_from_object in front of a textured wall 2.5 m away (mesh null: the wall only).
RenderedView Render(const synth::MeshPtr& mesh, const Eigen::Isometry3f& camera_from_object);
// The same with a second object (other at camera_from_other; not the target, so not in mask).
RenderedView RenderWith(const synth::MeshPtr& mesh, const Eigen::Isometry3f& camera_from_object,
                        const synth::MeshPtr& other, const Eigen::Isometry3f& camera_from_other);
// The same with the suite's Kinect v1 depth model (axial noise, edge loss, dropouts) from rng.
RenderedView RenderWithSensorNoise(const synth::MeshPtr& mesh,
                                   const Eigen::Isometry3f& camera_from_object, std::mt19937& rng);

// A pose at distance_m in front of the camera, turned by yaw (about y) and pitch (about x).
Eigen::Isometry3f PoseAt(float x_m, float y_m, float distance_m, float yaw_deg, float pitch_deg);

// Rotation angle (degrees) and translation distance (metres) between two poses.
float AngleDeg(const Eigen::Isometry3f& a, const Eigen::Isometry3f& b);
float DistanceM(const Eigen::Isometry3f& a, const Eigen::Isometry3f& b);

double MaskIou(const cv::Mat& a, const cv::Mat& b);

// The view as a plugin-ABI frame with Camera()'s intrinsics (pixels borrowed from v, which must
// outlive it), and the bounding box of a CV_8U mask: what a tracker test feeds the tracker.
RgbdbenchFrame FrameOf(const RenderedView& v, int index);
RgbdbenchBox BoxOf(const cv::Mat& mask);

}  // namespace rgbdbench::preimage::testing
