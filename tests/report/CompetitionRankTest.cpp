#include "harness/report/CompetitionRank.h"

#include <gtest/gtest.h>

namespace rgbdbench::harness {
namespace {

using Ranks = std::vector<std::optional<int>>;

TEST(CompetitionRank, TiesShareTheBetterRankAndSkipTheNext) {
    EXPECT_EQ(ComputeCompetitionRanks({0.9, 0.7, 0.7, 0.5}, Better::kHigher), (Ranks{1, 2, 2, 4}));
    EXPECT_EQ(ComputeCompetitionRanks({0.5, 0.9, 0.9, 0.9}, Better::kHigher), (Ranks{4, 1, 1, 1}));
}

TEST(CompetitionRank, LowerIsBetterReversesTheOrder) {
    EXPECT_EQ(ComputeCompetitionRanks({0.1, 0.3, 0.1}, Better::kLower), (Ranks{1, 3, 1}));
}

TEST(CompetitionRank, EntriesWithoutValueAreNeitherRankedNorCounted) {
    EXPECT_EQ(ComputeCompetitionRanks({std::nullopt, 0.2, 0.4}, Better::kHigher),
              (Ranks{std::nullopt, 2, 1}));
}

TEST(CompetitionRank, NeedsADirection) {
    EXPECT_THROW(ComputeCompetitionRanks({1.0}, Better::kNone), std::invalid_argument);
}

TEST(AverageRank, OtrInPtbTable1Is2Point36) {
    // OTR's ranks over the 11 PTB categories in the paper's Table 1.
    const auto average = ComputeAverageRank({2, 6, 2, 4, 1, 2, 1, 3, 2, 1, 2});
    ASSERT_TRUE(average);
    EXPECT_DOUBLE_EQ(*average, 26.0 / 11.0);
    EXPECT_EQ(FormatFixed(*average, 2), "2.36");
}

TEST(AverageRank, UndefinedWhenARankIsMissingOrThereAreNone) {
    EXPECT_FALSE(ComputeAverageRank({1, std::nullopt, 2}));
    EXPECT_FALSE(ComputeAverageRank({}));
}

}  // namespace
}  // namespace rgbdbench::harness
