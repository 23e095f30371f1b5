// Threshold curves: the fraction of frames that pass each threshold. The success plot thresholds
// overlaps (higher is better), the precision plot thresholds centre errors (lower is better).
#pragma once

#include <vector>

namespace rgbdbench::metrics {

// For each threshold t, the fraction of `overlaps` with overlap > t (strict) or >= t.
// All zeros when there are no overlaps.
std::vector<double> ComputeSuccessCurve(const std::vector<double>& overlaps,
                                        const std::vector<double>& thresholds, bool strict);

// For each threshold t (pixels), the fraction of `center_errors_px` with error <= t (OTB).
// All zeros when there are no errors.
std::vector<double> ComputePrecisionCurve(const std::vector<double>& center_errors_px,
                                          const std::vector<double>& thresholds_px);

// The area under a curve sampled at evenly spaced thresholds: the mean of its values
// (0 for an empty curve). For 21 thresholds 0..1 this is the OTB/STC AUC.
double ComputeAreaUnderCurve(const std::vector<double>& curve);

}  // namespace rgbdbench::metrics
