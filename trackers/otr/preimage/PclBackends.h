// The pre-image's PCL backends (issue 12: PCL where it earns its place), beside our own code and
// selected by options: registration (IcpBackend::kPclPointToPlane, kPclGicp) and organised-cloud
// normals (NormalBackend::kPclIntegralImage). This header includes no PCL: PclBackends.cpp is the
// one translation unit that compiles PCL's headers. (The model export stays our PLY writer:
// pcl::io's library needs 29 VTK libraries, which the plugin would then load; see docs/preimage.md.)
#pragma once

#include "DepthPreprocessing.h"
#include "ProjectiveIcp.h"
#include "SurfelModel.h"

namespace rgbdbench::preimage {

// Aligns model to frame starting at predicted with PCL's registration options.backend (not
// kProjective): the frame's finest-level points and the model's surfels visible at the
// prediction, each subsampled to options.pcl_max_points, correspondences within
// options.max_distance_m. The result is judged by ScoreAlignment, as our ICP's is.
IcpResult AlignWithPcl(const FramePyramid& frame, const SurfelModel& model,
                       const Eigen::Isometry3f& predicted, const IcpOptions& options);

// Normals of vertices (an organised cloud, z = 0 where missing) by PCL's integral-image
// estimation (average 3D gradient, smoothing window smoothing_px, no normal across a depth
// change of more than max_depth_change_factor * z): unit, facing the camera, zero where PCL finds
// none.
void ComputeNormalsPcl(const cv::Mat_<cv::Vec3f>& vertices, float smoothing_px,
                       float max_depth_change_factor, cv::Mat_<cv::Vec3f>& normals);

}  // namespace rgbdbench::preimage
