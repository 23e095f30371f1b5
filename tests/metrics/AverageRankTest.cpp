#include "metrics/AverageRank.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <stdexcept>

namespace rgbdbench::metrics {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

TEST(AverageRank, OtrPtbTable1) {
    // OTR's ranks in the 11 PTB categories of the OTR paper's Table 1; the paper prints 2.36.
    EXPECT_NEAR(ComputeAverageRank({2, 6, 2, 4, 1, 2, 1, 3, 2, 1, 2}), 2.36, 0.005);
}

TEST(AverageRank, TiesShareTheBestRank) {
    EXPECT_EQ(RankTrackers({{"a", 0.8}, {"b", 0.7}, {"c", 0.7}, {"d", 0.6}}),
              (std::map<std::string, int>{{"a", 1}, {"b", 2}, {"c", 2}, {"d", 4}}));
}

TEST(AverageRank, FromAScoreTable) {
    const AverageRankTable table = ComputeAverageRanks({
        {"human", {{"A", 0.8}, {"B", 0.7}, {"C", 0.7}, {"D", 0.6}}},
        {"rigid", {{"A", 0.5}, {"B", 0.6}, {"C", 0.4}, {"D", 0.6}}},
    });
    EXPECT_EQ(table.rank.at("rigid"),
              (std::map<std::string, int>{{"A", 3}, {"B", 1}, {"C", 4}, {"D", 1}}));
    EXPECT_EQ(table.average_rank,
              (std::map<std::string, double>{{"A", 2.0}, {"B", 1.5}, {"C", 3.0}, {"D", 2.5}}));
}

TEST(AverageRank, EveryCategoryMustScoreEveryTracker) {
    EXPECT_THAT(
        ([] {
            ComputeAverageRanks({{"human", {{"A", 0.8}, {"B", 0.7}}}, {"rigid", {{"A", 0.5}}}});
        }),
        ThrowsMessage<std::invalid_argument>(AllOf(HasSubstr("'rigid'"), HasSubstr("'B'"))));
    EXPECT_THAT(
        ([] {
            ComputeAverageRanks({{"human", {{"A", 0.8}}}, {"rigid", {{"A", 0.5}, {"C", 0.1}}}});
        }),
        ThrowsMessage<std::invalid_argument>(AllOf(HasSubstr("'human'"), HasSubstr("'C'"))));
    EXPECT_THROW(ComputeAverageRank({}), std::invalid_argument);
}

}  // namespace
}  // namespace rgbdbench::metrics
