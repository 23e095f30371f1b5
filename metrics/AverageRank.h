// PTB-style average rank: a tracker's rank in each category, averaged over the categories
// (docs/metrics.md: OTR's ranks 2,6,2,4,1,2,1,3,2,1,2 give 26/11 = 2.36).
#pragma once

#include <map>
#include <string>
#include <vector>

namespace rgbdbench::metrics {

// Rank of each tracker among `score_by_tracker` (higher score is better, rank 1 is best).
// Ties share the best rank of their group and the next rank is skipped ("1224" competition
// ranking, as leaderboards print it): scores 0.8, 0.7, 0.7, 0.6 rank 1, 2, 2, 4. Scores are
// compared exactly, so round them first to rank on printed values. Throws
// std::invalid_argument for a non-finite score.
std::map<std::string, int> RankTrackers(const std::map<std::string, double>& score_by_tracker);

// The mean of a tracker's per-category ranks. Throws std::invalid_argument for no ranks.
double ComputeAverageRank(const std::vector<int>& ranks);

struct AverageRankTable {
    std::map<std::string, std::map<std::string, int>> rank;  // [category][tracker]
    std::map<std::string, double> average_rank;              // [tracker]
};

// Ranks the trackers in every category of score[category][tracker] and averages each
// tracker's ranks. Every category must score the same trackers; otherwise throws
// std::invalid_argument naming the category and the tracker.
AverageRankTable ComputeAverageRanks(
    const std::map<std::string, std::map<std::string, double>>& score);

}  // namespace rgbdbench::metrics
