// The surfel model drawn into a small image at a pose: for each pixel the nearest camera-facing
// surfel (index, vertex and normal in the camera frame, intensity). This is the "predicted
// view" that projective data association (ICP), fusion and the mask projection look up.
#pragma once

#include <opencv2/core.hpp>

#include "PinholeCamera.h"
#include "SurfelModel.h"

namespace rgbdbench::preimage {

struct RenderOptions {
    float min_confidence = 0;  // surfels below are not drawn
    int max_splat_px = 2;      // a surfel covers up to this many pixels around its centre
};

// Invariant: index >= 0 exactly where a surfel was drawn; there vertices.z > 0 and normals are
// unit and face the camera.
struct ModelView {
    cv::Mat_<int> index;           // surfel index, -1 = nothing
    cv::Mat_<cv::Vec3f> vertices;  // camera frame, metres (z = 0 where nothing)
    cv::Mat_<cv::Vec3f> normals;   // camera frame
    cv::Mat_<float> intensity;     // gray in [0, 1] of the surfel colour
};

// The model at camera_from_object, seen by camera in an image of size.
ModelView RenderModel(const SurfelModel& model, const Eigen::Isometry3f& camera_from_object,
                      const PinholeCamera& camera, cv::Size size, const RenderOptions& options);

// The view one pyramid level coarser (PinholeCamera::Halved, size / 2): per 2x2 block the
// nearest drawn pixel. Cheaper than drawing every surfel again, and without holes.
ModelView HalveView(const ModelView& view);

// Gray level in [0, 1] of an R, G, B colour in [0, 255] (OpenCV's RGB2GRAY weights).
inline float Gray(const Eigen::Vector3f& rgb) {
    return (0.299f * rgb.x() + 0.587f * rgb.y() + 0.114f * rgb.z()) / 255.0f;
}

}  // namespace rgbdbench::preimage
