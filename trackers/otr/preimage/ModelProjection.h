// The pre-image's answer for the 2D tracker: the model projected at its current pose as a
// target mask in image coordinates (stable, camera-facing surfels; dilated; the largest
// connected component), and the aspect ratio of that mask's box.
#pragma once

#include <opencv2/core.hpp>

#include "PinholeCamera.h"
#include "SurfelModel.h"

namespace rgbdbench::preimage {

struct ProjectionOptions {
    float min_confidence = 3.0f;  // only stable surfels
    int dilation_px = 7;          // side of the elliptic structuring element
};

struct ProjectedMask {
    cv::Mat mask;         // CV_8U, image size, 255 = target; all zero when nothing projects
    int area_px = 0;
    cv::Rect box;         // of the mask
    float aspect = 0;     // box width / height (0 without a mask)
};

ProjectedMask ProjectModel(const SurfelModel& model, const Eigen::Isometry3f& camera_from_object,
                           const PinholeCamera& camera, cv::Size image_size,
                           const ProjectionOptions& options);

}  // namespace rgbdbench::preimage
