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
    // With the frame's depth: a surfel whose pixel measures a surface farther than this from it
    // (the model hangs over the background, or something covers it) is left out of the mask;
    // 0 = every surfel is drawn (ours; Co-Fusion draws every one).
    float depth_tolerance_m = 0.03f;
};

struct ProjectedMask {
    cv::Mat mask;  // CV_8U, image size, 255 = target; all zero when nothing projects
    int area_px = 0;
    cv::Rect box;      // of the mask
    float aspect = 0;  // box width / height (0 without a mask)
    // The per-frame quality signal (no ground truth needed): of the drawn surfels whose pixel
    // has a depth measurement, the share that the measurement agrees with (1 without depth).
    int agreeing = 0, contradicted = 0;
    float depth_agreement = 1;
};

// depth_mm: the frame's CV_16UC1 depth (0 = missing) for the depth test; empty = no test.
ProjectedMask ProjectModel(const SurfelModel& model, const Eigen::Isometry3f& camera_from_object,
                           const PinholeCamera& camera, cv::Size image_size,
                           const ProjectionOptions& options, const cv::Mat& depth_mm = cv::Mat());

// The projection's agreement with the 2D segmentation (both CV_8U, image size, non-zero =
// target), a quality signal needing no ground truth: their IoU inside the segmentation's
// bounding box (the segmentation is decided only inside the tracker's box; the projection's
// part outside it is not learnt from). 0 when either is empty.
float SegmentationAgreement(const cv::Mat& projection, const cv::Mat& segmentation);

}  // namespace rgbdbench::preimage
