#include "metrics/ThresholdCurve.h"

#include <algorithm>
#include <numeric>

namespace rgbdbench::metrics {
namespace {

template <typename Passes>
std::vector<double> FractionPassing(const std::vector<double>& values,
                                    const std::vector<double>& thresholds, Passes passes) {
    std::vector<double> curve;
    curve.reserve(thresholds.size());
    for (double t : thresholds) {
        const auto count =
            std::count_if(values.begin(), values.end(), [&](double v) { return passes(v, t); });
        curve.push_back(values.empty() ? 0.0 : static_cast<double>(count) / values.size());
    }
    return curve;
}

}  // namespace

std::vector<double> ComputeSuccessCurve(const std::vector<double>& overlaps,
                                        const std::vector<double>& thresholds, bool strict) {
    return FractionPassing(overlaps, thresholds,
                           [strict](double o, double t) { return strict ? o > t : o >= t; });
}

std::vector<double> ComputePrecisionCurve(const std::vector<double>& center_errors_px,
                                          const std::vector<double>& thresholds_px) {
    return FractionPassing(center_errors_px, thresholds_px,
                           [](double e, double t) { return e <= t; });
}

double ComputeAreaUnderCurve(const std::vector<double>& curve) {
    if (curve.empty()) return 0.0;
    return std::accumulate(curve.begin(), curve.end(), 0.0) / curve.size();
}

}  // namespace rgbdbench::metrics
