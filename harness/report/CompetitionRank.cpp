#include "harness/report/CompetitionRank.h"

#include <stdexcept>

namespace rgbdbench::harness {

std::vector<std::optional<int>> ComputeCompetitionRanks(
    const std::vector<std::optional<double>>& values, Better better) {
    if (better == Better::kNone) {
        throw std::invalid_argument("ComputeCompetitionRanks: a ranked score needs a direction");
    }
    std::vector<std::optional<int>> ranks(values.size());
    for (size_t i = 0; i < values.size(); ++i) {
        if (!values[i]) continue;
        int better_count = 0;
        for (const auto& other : values) {
            if (!other) continue;
            if (better == Better::kHigher ? *other > *values[i] : *other < *values[i]) {
                ++better_count;
            }
        }
        ranks[i] = 1 + better_count;
    }
    return ranks;
}

std::optional<double> ComputeAverageRank(const std::vector<std::optional<int>>& ranks) {
    if (ranks.empty()) return std::nullopt;
    double sum = 0;
    for (const auto& rank : ranks) {
        if (!rank) return std::nullopt;
        sum += *rank;
    }
    return sum / static_cast<double>(ranks.size());
}

}  // namespace rgbdbench::harness
