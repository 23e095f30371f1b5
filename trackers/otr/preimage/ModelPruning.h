// Keeping the surfel model the size of the object (issue 18): on a long sequence the target is
// seen again and again from views already fused. Fusion itself adds no near-duplicates
// (FusionOptions::skip_occupied); the two rules here remove what is left:
//   - Contamination: a surfel that the frame keeps contradicting (it faces the camera, nothing is
//     in front of it, and yet the target mask rejects its pixel or the measured surface lies
//     behind it) for several fitted frames in a row is removed: background that the segmentation
//     once let in goes again.
//   - The budget: a hard cap on the count; beyond it the least confident, longest unconfirmed
//     surfels go first. Every per-frame cost of the pre-image is linear in the count, so this
//     bounds the cost per frame for a sequence of any length.
#pragma once

#include <opencv2/core.hpp>

#include "PinholeCamera.h"
#include "SurfelModel.h"

namespace rgbdbench::preimage {

struct PruningOptions {
    // Consecutive fitted frames a surfel may be contradicted before it is removed; 0 disables.
    int remove_after_misses = 10;
    float miss_depth_tolerance_m = 0.03f;  // |measured - surfel depth| that still agrees
    int max_surfels = 150000;              // the budget; 0 = unlimited
};

struct PruningStats {
    int contradicted = 0, over_budget = 0;
};

// Counts one more miss for every surfel that the frame contradicts at model.camera_from_object
// and clears it for every surfel it confirms, then removes the surfels with remove_after_misses
// misses. target: CV_8U image-size mask of the target's pixels (the fused ones); support: the
// pixels where target was decided (outside it a surfel is neither confirmed nor contradicted);
// depth_mm: CV_16UC1 image (0 = missing, no evidence). Returns the count removed.
int RemoveContradicted(const cv::Mat& depth_mm, const cv::Mat& target, const cv::Rect& support,
                       const PinholeCamera& camera, const PruningOptions& options,
                       SurfelModel& model);

// Keeps at most max_surfels: the stable and recently confirmed first, then the more confident.
// Returns the count removed.
int EnforceBudget(int max_surfels, float stable_confidence, SurfelModel& model);

}  // namespace rgbdbench::preimage
