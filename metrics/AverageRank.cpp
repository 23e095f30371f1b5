#include "metrics/AverageRank.h"

#include <cmath>
#include <numeric>
#include <stdexcept>

namespace rgbdbench::metrics {

std::map<std::string, int> RankTrackers(const std::map<std::string, double>& score_by_tracker) {
    std::map<std::string, int> rank;
    for (const auto& [tracker, score] : score_by_tracker) {
        if (!std::isfinite(score)) {
            throw std::invalid_argument("tracker '" + tracker + "' has a non-finite score");
        }
        int better = 0;
        for (const auto& [other, other_score] : score_by_tracker) better += other_score > score;
        rank[tracker] = better + 1;
    }
    return rank;
}

double ComputeAverageRank(const std::vector<int>& ranks) {
    if (ranks.empty()) throw std::invalid_argument("average rank of no categories");
    return std::accumulate(ranks.begin(), ranks.end(), 0.0) / ranks.size();
}

AverageRankTable ComputeAverageRanks(
    const std::map<std::string, std::map<std::string, double>>& score) {
    AverageRankTable table;
    if (score.empty()) return table;
    const auto& [first_category, first_scores] = *score.begin();
    auto require = [](const std::map<std::string, double>& from, const std::string& category,
                      const std::map<std::string, double>& scores) {
        for (const auto& [tracker, unused] : from) {
            if (!scores.count(tracker)) {
                throw std::invalid_argument("category '" + category +
                                            "' has no score for tracker '" + tracker + "'");
            }
        }
    };
    for (const auto& [category, score_by_tracker] : score) {
        require(first_scores, category, score_by_tracker);
        require(score_by_tracker, first_category, first_scores);
        table.rank[category] = RankTrackers(score_by_tracker);
    }
    for (const auto& [tracker, unused] : first_scores) {
        std::vector<int> ranks;
        for (const auto& [category, rank_by_tracker] : table.rank) {
            ranks.push_back(rank_by_tracker.at(tracker));
        }
        table.average_rank[tracker] = ComputeAverageRank(ranks);
    }
    return table;
}

}  // namespace rgbdbench::metrics
