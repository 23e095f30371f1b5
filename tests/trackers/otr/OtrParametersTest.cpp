// The plugin's parameters: defaults round-trip, unknown keys and bad values name the key.
#include "OtrParameters.h"
#include "core/OccluderCue.h"
#include "preimage/Preimage.h"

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
    EXPECT_TRUE(p.preimage);  // OTR
    EXPECT_TRUE(p.view_specific);
    EXPECT_FLOAT_EQ(p.snapshot_aspect_threshold, 0.20f);
    EXPECT_EQ(p.snapshot_evaluation_interval_frames, 5);
    EXPECT_FLOAT_EQ(p.redetection_growth, 1.07f);
    EXPECT_TRUE(p.redetection_needs_both_cues);
    EXPECT_FLOAT_EQ(p.preimage_bilateral_sigma_space_px, 4.5f);
    EXPECT_FLOAT_EQ(p.preimage_bilateral_sigma_depth_m, 0.03f);
    EXPECT_EQ(p.icp_iterations_coarse, 4);
    EXPECT_EQ(p.icp_iterations_middle, 5);
    EXPECT_EQ(p.icp_iterations_fine, 10);
    EXPECT_FLOAT_EQ(p.icp_max_distance_m, 0.10f);
    EXPECT_FLOAT_EQ(p.icp_max_normal_angle_deg, 20.0f);
    EXPECT_FLOAT_EQ(p.icp_error_threshold, 5e-4f);
    EXPECT_EQ(p.projection_dilation_px, 7);
    EXPECT_EQ(p.projection_min_area_px, 500);
    EXPECT_TRUE(p.export_model_path.empty());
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
    EXPECT_TRUE(p.presence_lost_needs_both_cues);
    EXPECT_TRUE(p.freeze_learning_on_area_cue);  // the reference implementation's update flag
    // Ours, and the segmenter's own default.
    EXPECT_FLOAT_EQ(p.occluder_margin_mm, OccluderOptions{}.margin_mm);
    EXPECT_FLOAT_EQ(p.occluder_margin_growth_mm, OccluderOptions{}.margin_growth_mm);
    EXPECT_FLOAT_EQ(p.occluder_reference_fraction, OccluderOptions{}.reference_fraction);
    // The default JSON lists every key and parses back to the same values.
    const auto defaults = nlohmann::json::parse(OtrDefaultParametersJson());
    EXPECT_EQ(defaults.size(), 100u);
    EXPECT_EQ(ToJson(ParseOtrParameters(OtrDefaultParametersJson())), OtrDefaultParametersJson());
}

// The pre-image's own option structs have defaults too (its tests use them); the plugin's must be
// the same numbers, so that the JSON face and the library never drift apart.
TEST(OtrParameters, PreimageDefaultsAreThePreimageLibrarys) {
    const OtrParameters p;
    const preimage::PreimageOptions o;
    EXPECT_FLOAT_EQ(p.icp_min_inliers_kept, o.icp.min_inliers_kept);
    EXPECT_EQ(p.icp_fine_stride_px, o.icp.fine_stride_px);
    EXPECT_FLOAT_EQ(p.icp_convergence_m, o.icp.convergence_m);
    EXPECT_FLOAT_EQ(p.icp_convergence_rad, o.icp.convergence_rad);
    EXPECT_DOUBLE_EQ(p.icp_degenerate_eigenvalue_ratio, o.icp.degenerate_eigenvalue_ratio);
    EXPECT_EQ(p.surfel_max_splat_px, o.icp.max_splat_px);
    EXPECT_EQ(p.surfel_max_splat_px, o.fusion.max_splat_px);
    EXPECT_EQ(p.preimage_restart_after_failures, o.restart_after_failures);
    EXPECT_FLOAT_EQ(p.preimage_restart_min_pixels_per_surfel, o.restart_min_pixels_per_surfel);
    EXPECT_FLOAT_EQ(p.icp_max_distance_m, o.icp.max_distance_m);
    EXPECT_FLOAT_EQ(p.icp_error_threshold, o.icp.error_threshold);
    EXPECT_EQ(p.icp_min_inliers, o.icp.min_inliers);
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
    EXPECT_NE(ErrorOf(R"({"variant": "otr_3d_vs"})").find("unknown parameter 'variant'"),
              std::string::npos);  // replaced by "preimage"
    EXPECT_NE(ErrorOf(R"({"preimage": "yes"})").find("'preimage'"), std::string::npos);
    EXPECT_NE(ErrorOf(R"({"icp_pyramid_levels": 4})").find("'icp_pyramid_levels'"),
              std::string::npos);
    EXPECT_NE(ErrorOf(R"({"icp_error_threshold": 0})").find("'icp_error_threshold'"),
              std::string::npos);
    EXPECT_NE(ErrorOf(R"({"filter_learning_rate": 2})").find("'filter_learning_rate'"),
              std::string::npos);
    EXPECT_NE(ErrorOf("[1]").find("JSON object"), std::string::npos);
    EXPECT_NE(ErrorOf(R"({"snapshot_evaluation_interval_frames": 0})")
                  .find("'snapshot_evaluation_interval_frames'"),
              std::string::npos);
    EXPECT_NE(ErrorOf(R"({"snapshot_aspect_threshold": -0.1})").find("'snapshot_aspect_threshold'"),
              std::string::npos);
}

TEST(OtrParameters, ViewSpecificWithoutPreimageIsRefusedNamingBothKeys) {
    const std::string e = ErrorOf(R"({"preimage": false})");
    EXPECT_NE(e.find("'view_specific'"), std::string::npos) << e;
    EXPECT_NE(e.find("'preimage'"), std::string::npos) << e;
    // The three variants of the paper's Table 3.
    EXPECT_EQ(ErrorOf(R"({"preimage": false, "view_specific": false})"), "");
    EXPECT_EQ(ErrorOf(R"({"preimage": true, "view_specific": false})"), "");
    EXPECT_EQ(ErrorOf(R"({"preimage": true, "view_specific": true})"), "");
}

}  // namespace
}  // namespace rgbdbench::otr
