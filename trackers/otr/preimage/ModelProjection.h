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
    // Erode by the same element after the dilation (a morphological closing): the gaps between
    // surfel centres still close, but the outline no longer grows by half the element, which
    // on a small target is a large share of its area (ours; false: the dilation alone).
    bool closing = false;
    // With the frame's depth: a surfel whose pixel measures a surface farther than this from it
    // (the model hangs over the background, or something covers it) is left out of the mask;
    // 0 = every surfel is drawn (ours; Co-Fusion draws every one).
    float depth_tolerance_m = 0.03f;
    // The aspect from the authors' greedy 'ratio' box fit of the mask (MaskBoxFit.h), which
    // ignores thin appendages and strays (adopted: docs/otr-vs-reference.md section 6); false:
    // the mask's min-max box (ours). The mask's box is the min-max one either way.
    bool ratio_aspect_fit = true;
    // Co-Fusion's adaptive threshold, as OTR runs it (Core/CoFusion.cpp 362-366, the object
    // model's start 0.01 in GUI/MainController.cpp 146): the threshold starts at
    // adaptive_initial_confidence and, after every fitted frame, becomes
    //     min(max(threshold, avg_t), adaptive_max_confidence),
    // where avg_t is the model's confidence averaged over the whole image, 0 where it is not
    // seen (Core/Segmentation/Segmentation.cpp 202-214 average it over SLIC superpixels; we
    // take the projected mask's area over the image's times the drawn surfels' mean
    // confidence). false: min_confidence, fixed (ours).
    bool adaptive_confidence = false;
    float adaptive_initial_confidence = 0.01f;
    float adaptive_max_confidence = 9.0f;
};

struct ProjectedMask {
    cv::Mat mask;  // CV_8U, image size, 255 = target; all zero when nothing projects
    int area_px = 0;
    cv::Rect box;      // of the mask
    float aspect = 0;  // box width / height, or ratio_aspect_fit's (0 without a mask)
    // The per-frame quality signal (no ground truth needed): of the drawn surfels whose pixel
    // has a depth measurement, the share that the measurement agrees with (1 without depth).
    int agreeing = 0, contradicted = 0;
    float depth_agreement = 1;
    // The drawn surfels (confident, camera-facing, in the image, not contradicted by depth):
    // how many, and their mean confidence.
    int drawn = 0;
    float mean_confidence = 0;
};

// Co-Fusion's rule (ProjectionOptions::adaptive_confidence): the next threshold from the
// current one and a projection made with it (image_area_px: the frame's pixel count).
float NextConfidenceThreshold(float threshold, const ProjectedMask& projection,
                              double image_area_px, const ProjectionOptions& options);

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
