// From a masked crop of the depth image to what ICP and fusion consume: bilateral-filtered
// depth, back-projected vertices, central-difference normals and intensity, on a pyramid.
// Only the crop around the target is processed (the pre-image never looks at the scene).
#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "PinholeCamera.h"

namespace rgbdbench::preimage {

// How the pre-image's normals are estimated (issue 12: PCL's beside ours).
enum class NormalBackend {
    kCentralDifferences,  // ours: cross product of the 4-neighbours' differences
    kPclIntegralImage,    // pcl::IntegralImageNormalEstimation (average 3D gradient)
};

struct DepthPreprocessingOptions {
    NormalBackend normal_backend = NormalBackend::kCentralDifferences;
    float pcl_normal_smoothing_px = 5.0f;       // kPclIntegralImage's window (level 0; halved per
                                                // level, at least 2.5: PCL computes none
                                                // at 2 or less)
    float pcl_max_depth_change_factor = 0.02f;  // ... no normal across a jump of this * z
    float bilateral_sigma_space_px = 4.5f;
    float bilateral_sigma_depth_m = 0.03f;
    int bilateral_radius_px = 6;     // kernel side 2 r + 1; 0 disables the filter
    float min_depth_m = 0.1f;        // nearer depth is "missing"
    float max_depth_jump_m = 0.05f;  // neighbours farther apart in z: no normal there
    int pyramid_levels = 3;          // level k is downsampled by 2^k
};

// One pyramid level of the crop. Pixels without a measurement have z = 0 in vertices and a zero
// normal. Invariant: normals are unit or zero and face the camera (n . v < 0).
struct FrameLevel {
    PinholeCamera camera;          // of this level's crop
    cv::Mat_<cv::Vec3f> vertices;  // camera frame, metres
    cv::Mat_<cv::Vec3f> normals;
    cv::Mat_<float> intensity;  // gray in [0, 1]
};

struct FramePyramid {
    cv::Rect roi;                    // the crop, full-resolution image pixels
    std::vector<FrameLevel> levels;  // [0] = full resolution
    cv::Mat color;                   // CV_8UC3 R,G,B of the crop (level 0)
};

// The crop roi of depth_mm (CV_16UC1, 0 = missing) and rgb (CV_8UC3 R,G,B), keeping only
// pixels where mask (CV_8U, image size, non-zero = target; empty = all) is set. roi is clipped to
// the image and shrunk to a multiple of 2^(levels-1). Throws std::invalid_argument on sizes that
// do not match.
FramePyramid PreprocessDepth(const cv::Mat& depth_mm, const cv::Mat& rgb, const cv::Mat& mask,
                             const PinholeCamera& camera, cv::Rect roi,
                             const DepthPreprocessingOptions& options);

// Vertices and normals of a metric depth map (CV_32F, 0 = missing) seen by camera.
void ComputeVerticesAndNormals(const cv::Mat_<float>& depth_m, const PinholeCamera& camera,
                               float max_depth_jump_m, cv::Mat_<cv::Vec3f>& vertices,
                               cv::Mat_<cv::Vec3f>& normals);

}  // namespace rgbdbench::preimage
