// Ranks of competitors on one score, and their mean over several scores (PTB "Avg. Rank").
// (metrics/ has no AverageRank.h; this is the report's own, used by the category tables.)
#pragma once

#include <optional>
#include <vector>

#include "harness/report/Table.h"

namespace rgbdbench::harness {

// Competition ranking ("1224"): an entry's rank is 1 + the number of entries strictly better,
// so tied entries share the better rank and the next rank is skipped. Entries without a value
// get no rank and do not count for the others. Rank 1 is the best.
std::vector<std::optional<int>> ComputeCompetitionRanks(
    const std::vector<std::optional<double>>& values, Better better);

// Mean of the ranks (PTB Avg. Rank: OTR's 2,6,2,4,1,2,1,3,2,1,2 -> 26/11 = 2.36); nullopt when
// there are none or any is missing, since a mean over fewer scores is not comparable.
std::optional<double> ComputeAverageRank(const std::vector<std::optional<int>>& ranks);

}  // namespace rgbdbench::harness
