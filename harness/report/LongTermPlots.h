// The long-term plots of the VOT toolkit's analysis: tracking precision against recall, and the
// F-score against the normalized threshold, one curve per variant (legend "name [F]", best
// first), for the profiles that report long-term scores (metrics::ReportsLongTermScores).
#pragma once

#include <string>
#include <vector>

#include "harness/report/Plot.h"

namespace rgbdbench::harness {

// The precision-recall plot (x recall, y precision, one point per threshold from the highest)
// and the F-score plot (x the threshold's rank normalized to 0 = highest .. 1 = lowest, as the
// toolkit plots it) of `category` ("" = all sequences). Points whose value is not finite (the
// toolkit's NaN F) are left out. Empty when no variant has a long-term curve there.
std::vector<Plot> BuildLongTermPlots(const ExperimentEvaluation& experiment,
                                     const ProfileEvaluation& profile,
                                     const std::string& category = "");

}  // namespace rgbdbench::harness
