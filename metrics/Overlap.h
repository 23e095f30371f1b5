// Per-frame comparisons of a tracker box with the ground truth: IoU, PASCAL overlap, centre error.
#pragma once

#include <optional>

#include "metrics/Box.h"

namespace rgbdbench::metrics {

// Intersection over union of two present boxes. Negative sizes count as zero; two zero-area
// boxes (empty union) have IoU 0.
double ComputeIoU(const Box& a, const Box& b, PixelConvention convention);

// PASCAL overlap of one frame (docs/metrics.md, paper eq. 2): IoU when both boxes are present
// (IsPresent), 0 when exactly one is, and when neither is: 1 if both_absent_counts_as_one,
// otherwise std::nullopt (the frame is not scored).
std::optional<double> ComputePascalOverlap(const MaybeBox& ground_truth, const MaybeBox& prediction,
                                           PixelConvention convention,
                                           bool both_absent_counts_as_one);

struct Point {
    double x = 0, y = 0;
};

// Continuous centre (x + w/2, y + h/2) or OTB's inclusive centre (x + (w-1)/2, y + (h-1)/2).
Point BoxCenter(const Box& box, PixelConvention convention);

// Distance in pixels between the two centres. Frames without a ground-truth box have no centre
// error (std::nullopt: they are left out of precision); a missing tracker box while the target
// is visible is an infinite error (the frame fails every precision threshold).
std::optional<double> ComputeCenterError(const MaybeBox& ground_truth, const MaybeBox& prediction,
                                         PixelConvention convention);

}  // namespace rgbdbench::metrics
