#include "metrics/MetricProfile.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <stdexcept>

namespace rgbdbench::metrics {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

TEST(MetricProfile, EveryListedNameResolvesToItselfWithADescription) {
    for (const std::string& name : MetricProfileNames()) {
        SCOPED_TRACE(name);
        const MetricProfile profile = GetMetricProfile(name);
        EXPECT_EQ(profile.name, name);
        EXPECT_FALSE(profile.description.empty());
        EXPECT_EQ(profile.description.find('\n'), std::string::npos);
        ASSERT_EQ(profile.success_thresholds.size(), 21u);
        EXPECT_EQ(profile.success_thresholds[3], 0.15);  // i / 20, not accumulated 0.05 steps
        EXPECT_EQ(profile.success_thresholds.back(), 1.0);
        EXPECT_EQ(profile.precision_score_threshold_px, 20.0);
    }
}

TEST(MetricProfile, UnknownNameListsTheValidOnes) {
    EXPECT_THAT([] { GetMetricProfile("vot2019"); },
                ThrowsMessage<std::invalid_argument>(AllOf(HasSubstr("'vot2019'"), HasSubstr("ptb"),
                                                           HasSubstr("stc_per_sequence"))));
}

TEST(MetricProfile, ProtocolOptions) {
    const MetricProfile ptb = GetMetricProfile("ptb");
    EXPECT_EQ(ptb.pixel_convention, PixelConvention::kContinuous);
    EXPECT_EQ(ptb.averaging, Averaging::kFramesPooled);
    EXPECT_FALSE(ptb.success_rate_strict);
    EXPECT_TRUE(ptb.success_strict);
    EXPECT_TRUE(ptb.both_absent_counts_as_one);

    const MetricProfile stc = GetMetricProfile("stc");
    EXPECT_EQ(stc.averaging, Averaging::kFramesPooled);
    EXPECT_TRUE(stc.success_strict);
    EXPECT_TRUE(stc.score_first_frame);
    EXPECT_EQ(GetMetricProfile("stc_per_sequence").averaging, Averaging::kPerSequence);

    const MetricProfile otb = GetMetricProfile("otb");
    EXPECT_EQ(otb.pixel_convention, PixelConvention::kInclusive);
    EXPECT_EQ(otb.averaging, Averaging::kPerSequence);
    EXPECT_TRUE(otb.success_strict);
    ASSERT_EQ(otb.precision_thresholds_px.size(), 51u);
    EXPECT_EQ(otb.precision_thresholds_px.back(), 50.0);

    EXPECT_EQ(GetMetricProfile("vot_lt").averaging, Averaging::kPerSequence);
}

}  // namespace
}  // namespace rgbdbench::metrics
