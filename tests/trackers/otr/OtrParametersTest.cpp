// The plugin's parameters: defaults round-trip, unknown keys and bad values name the key.
#include "OtrParameters.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <rgbdbench/plugin.hpp>

namespace rgbdbench::otr {
namespace {

std::string ErrorOf(const std::string& json) {
    try {
        ParseOtrParameters(json);
    } catch (const BadParameters& e) {
        return e.what();
    }
    return "";
}

TEST(OtrParameters, DefaultsAreAlgorithmMdsAndRoundTrip) {
    const OtrParameters p = ParseOtrParameters("{}");
    EXPECT_EQ(p.variant, "otr_3d_vs");
    EXPECT_FLOAT_EQ(p.padding, 3.0f);
    EXPECT_EQ(p.template_size_px, 200);
    EXPECT_FLOAT_EQ(p.admm_lambda, 0.05f);
    EXPECT_EQ(p.admm_iterations, 4);
    EXPECT_FLOAT_EQ(p.filter_learning_rate, 0.03f);
    EXPECT_EQ(p.scale_count, 33);
    EXPECT_FLOAT_EQ(p.scale_step, 1.02f);
    EXPECT_EQ(p.color_bins, 8);
    EXPECT_EQ(p.depth_bins, 101);
    EXPECT_FLOAT_EQ(p.presence_ratio_threshold, 0.67f);
    EXPECT_FLOAT_EQ(p.presence_area_ratio_threshold, 0.11f);
    EXPECT_EQ(p.presence_history_frames, 30);
    // The default JSON lists every key and parses back to the same values.
    const auto defaults = nlohmann::json::parse(OtrDefaultParametersJson());
    EXPECT_EQ(defaults.size(), 50u);
    EXPECT_EQ(ToJson(ParseOtrParameters(OtrDefaultParametersJson())), OtrDefaultParametersJson());
}

TEST(OtrParameters, OverridesKeepTheOtherDefaults) {
    const OtrParameters p = ParseOtrParameters(R"({"scale_count": 17, "use_gray": false})");
    EXPECT_EQ(p.scale_count, 17);
    EXPECT_FALSE(p.use_gray);
    EXPECT_TRUE(p.use_hog);
}

TEST(OtrParameters, UnknownKeyWrongTypeAndBadValueNameTheKey) {
    EXPECT_NE(ErrorOf(R"({"admm_iteration": 4})").find("unknown parameter 'admm_iteration'"),
              std::string::npos);
    EXPECT_NE(ErrorOf(R"({"scale_step": "big"})").find("'scale_step'"), std::string::npos);
    EXPECT_NE(ErrorOf(R"({"scale_count": 32})").find("'scale_count'"), std::string::npos);
    EXPECT_NE(ErrorOf(R"({"variant": "otr"})").find("'variant'"), std::string::npos);
    EXPECT_NE(ErrorOf(R"({"filter_learning_rate": 2})").find("'filter_learning_rate'"),
              std::string::npos);
    EXPECT_NE(ErrorOf("[1]").find("JSON object"), std::string::npos);
}

}  // namespace
}  // namespace rgbdbench::otr
