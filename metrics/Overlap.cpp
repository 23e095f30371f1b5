#include "metrics/Overlap.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rgbdbench::metrics {
namespace {

// The pixel that x2 = x + w - 1 takes away and the intersection adds back (inclusive only).
double InclusivePixel(PixelConvention convention) {
    return convention == PixelConvention::kInclusive ? 1.0 : 0.0;
}

// Length of the overlap of [a0, a0 + a_len) and [b0, b0 + b_len) in `convention`'s pixels.
double OverlapLength(double a0, double a_len, double b0, double b_len, PixelConvention convention) {
    const double one = InclusivePixel(convention);
    const double a1 = a0 + a_len - one;
    const double b1 = b0 + b_len - one;
    return std::max(0.0, std::min(a1, b1) - std::max(a0, b0) + one);
}

double Area(const Box& box) { return std::max(0.0, box.w) * std::max(0.0, box.h); }

}  // namespace

double ComputeIoU(const Box& a, const Box& b, PixelConvention convention) {
    if (Area(a) == 0.0 || Area(b) == 0.0) return 0.0;
    const double intersection = OverlapLength(a.x, a.w, b.x, b.w, convention) *
                                OverlapLength(a.y, a.h, b.y, b.h, convention);
    return intersection / (Area(a) + Area(b) - intersection);
}

std::optional<double> ComputePascalOverlap(const MaybeBox& ground_truth, const MaybeBox& prediction,
                                           PixelConvention convention,
                                           bool both_absent_counts_as_one) {
    const bool has_truth = IsPresent(ground_truth);
    const bool has_prediction = IsPresent(prediction);
    if (has_truth && has_prediction) return ComputeIoU(*ground_truth, *prediction, convention);
    if (has_truth || has_prediction) return 0.0;
    if (both_absent_counts_as_one) return 1.0;
    return std::nullopt;
}

Point BoxCenter(const Box& box, PixelConvention convention) {
    const double one = InclusivePixel(convention);
    return Point{box.x + (box.w - one) / 2, box.y + (box.h - one) / 2};
}

std::optional<double> ComputeCenterError(const MaybeBox& ground_truth, const MaybeBox& prediction,
                                         PixelConvention convention) {
    if (!IsPresent(ground_truth)) return std::nullopt;
    if (!IsPresent(prediction)) return std::numeric_limits<double>::infinity();
    const Point a = BoxCenter(*ground_truth, convention);
    const Point b = BoxCenter(*prediction, convention);
    return std::hypot(a.x - b.x, a.y - b.y);
}

}  // namespace rgbdbench::metrics
