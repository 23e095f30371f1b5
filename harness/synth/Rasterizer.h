// A CPU z-buffer rasteriser: triangles clipped at the near plane, perspective-correct texture
// coordinates, Lambertian shading, no anti-aliasing (so the object-id image is exact: the
// ground truth mask is the set of pixels whose nearest surface belongs to the target).
#pragma once

#include <opencv2/core.hpp>

#include "harness/synth/Scene.h"

namespace rgbdbench::synth {

struct RenderedFrame {
    cv::Mat rgb;        // CV_8UC3, R,G,B; noise-free
    cv::Mat depth_m;    // CV_32FC1, z along the optical axis in metres; 0 where nothing is drawn
    cv::Mat object_id;  // CV_8UC1, SceneObject::id of the nearest surface (0 where nothing)
};

constexpr double kNearPlaneM = 0.05;

// Throws harness::Error for a camera of non-positive size or focal length.
RenderedFrame RenderScene(const FrameScene& scene);

// The pixels the mesh would cover if it were alone in front of the camera, on a canvas
// extended by margin_px on every side (to measure how much of a target is outside the image).
// Depth-test free; CV_8UC1 of (width + 2 margin) x (height + 2 margin), 255 = covered.
cv::Mat RenderSilhouette(const Mesh& mesh, const Eigen::Isometry3d& camera_from_object,
                         const PinholeCamera& camera, int margin_px);

}  // namespace rgbdbench::synth
