// The plugin's parameters: defaults round-trip, unknown keys and bad values name the key.
#include "OtrParameters.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <rgbdbench/plugin.hpp>
#include <utility>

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
    EXPECT_FLOAT_EQ(p.snapshots.aspect_threshold, 0.20f);
    EXPECT_EQ(p.snapshots.evaluation_interval_frames, 5);
    EXPECT_FLOAT_EQ(p.redetection.growth, 1.07f);
    EXPECT_TRUE(p.presence.recovery_needs_both_cues);
    EXPECT_FLOAT_EQ(p.preimage_options.depth.bilateral_sigma_space_px, 4.5f);
    EXPECT_FLOAT_EQ(p.preimage_options.depth.bilateral_sigma_depth_m, 0.03f);
    EXPECT_EQ(p.preimage_options.icp.iterations[2], 4);
    EXPECT_EQ(p.preimage_options.icp.iterations[1], 5);
    EXPECT_EQ(p.preimage_options.icp.iterations[0], 10);
    EXPECT_FLOAT_EQ(p.preimage_options.icp.max_distance_m, 0.10f);
    EXPECT_FLOAT_EQ(p.preimage_options.icp.max_normal_angle_deg, 20.0f);
    EXPECT_FLOAT_EQ(p.preimage_options.icp.error_threshold, 5e-4f);
    EXPECT_DOUBLE_EQ(p.preimage_options.icp.degenerate_eigenvalue_ratio, 0.001);
    EXPECT_FLOAT_EQ(p.preimage_options.icp.min_model_coverage, 0.4f);
    EXPECT_EQ(p.preimage_options.projection.dilation_px, 7);
    EXPECT_EQ(p.preimage_options.min_mask_area_px, 500);
    EXPECT_FLOAT_EQ(p.preimage_options.projection.depth_tolerance_m, 0.03f);
    EXPECT_TRUE(p.preimage_options.fusion.skip_occupied);
    EXPECT_FLOAT_EQ(p.preimage_options.min_segmentation_agreement, 0.6f);  // docs/preimage.md
    EXPECT_FLOAT_EQ(p.preimage_options.min_depth_agreement, 0.0f);
    EXPECT_EQ(p.preimage_options.pruning.max_surfels, 150000);
    EXPECT_TRUE(p.export_model_path.empty());
    EXPECT_FLOAT_EQ(p.padding, 3.0f);
    EXPECT_EQ(p.template_size_px, 200);
    EXPECT_FLOAT_EQ(p.admm.lambda, 0.05f);
    EXPECT_EQ(p.admm.iterations, 4);
    EXPECT_FLOAT_EQ(p.filter_learning_rate, 0.03f);
    EXPECT_EQ(p.scale.scales, 33);
    EXPECT_FLOAT_EQ(p.scale.step, 1.02f);
    EXPECT_EQ(p.segmentation.color_bins, 8);
    EXPECT_EQ(p.segmentation.depth_bins, 101);
    EXPECT_FLOAT_EQ(p.presence.ratio_threshold, 0.67f);
    EXPECT_FLOAT_EQ(p.presence.area_ratio_threshold, 0.11f);
    EXPECT_EQ(p.presence.history_frames, 30);
    EXPECT_TRUE(p.presence.lost_needs_both_cues);
    EXPECT_TRUE(p.rules.freeze_learning_on_area_cue);  // the reference implementation's update flag
    EXPECT_EQ(p.snapshots.max_count, 10);              // ours
    // The reference code's class priors, adopted; the rest ours (docs/otr-vs-reference.md,
    // section 2).
    EXPECT_FLOAT_EQ(p.segmentation.class_prior_object, 0.375f);
    EXPECT_FLOAT_EQ(p.segmentation.class_prior_background, 5.0f / 3.0f);
    EXPECT_TRUE(p.snapshots.own_reference);  // ours (issue 12)
    EXPECT_FLOAT_EQ(p.segmentation.kernel_radius_half_sizes, 1.0f);
    EXPECT_FLOAT_EQ(p.segmentation.background_ring_box_sizes, 0.0f);
    EXPECT_FALSE(p.segmentation.foreground_from_mask);
    EXPECT_FLOAT_EQ(p.segmentation.depth_fg_peak_regulariser, 0.0f);
    // Ours: the foreground depth histogram follows the target's depth (docs/results.md, "Off
    // the renderings the defaults were chosen on").
    EXPECT_TRUE(p.segmentation.depth_fg_follows_motion);
    EXPECT_FLOAT_EQ(p.segmentation.depth_fg_max_motion_bins, 3.0f);
    EXPECT_FLOAT_EQ(p.segmentation.depth_fg_min_depth_fraction, 0.5f);
    // One depth bin per depth, the authors' (docs/results.md, "Linear depth bins").
    EXPECT_FALSE(p.segmentation.depth_soft_bins);
    // The learning mask (issue 17, item 1): the authors', adopted.
    EXPECT_FALSE(p.learning_mask.clip_projection_to_box);
    EXPECT_EQ(p.learning_mask.resampling, LearningMaskOptions::kNearest);
    EXPECT_EQ(p.learning_mask.dilation_cells, 1);
    EXPECT_FALSE(p.foreground_from_projection);
    // The snapshots (issue 17, item 3): before the update, from the initial box (the authors').
    EXPECT_TRUE(p.snapshot_before_update);
    EXPECT_EQ(p.snapshot_initial_aspect, OtrParameters::kInitialAspectBox);
    // Item 5: ours.
    EXPECT_FALSE(p.snapshots.current_weights);
    EXPECT_FALSE(p.snapshots.adoption_moves);  // ours, measured and off
    EXPECT_FALSE(p.presence.history_includes_current);
    // The rest (section 6): the authors' re-detection, histogram restart and aspect fit adopted;
    // their DSST and adaptive projection threshold not.
    EXPECT_TRUE(p.redetection.uniform_channel_weights);
    EXPECT_TRUE(p.redetection.snapshots_only);
    EXPECT_TRUE(p.snapshot_at_loss);
    EXPECT_TRUE(p.redetection_keeps_color_histograms);
    EXPECT_TRUE(p.preimage_options.projection.ratio_aspect_fit);
    EXPECT_FALSE(p.scale.square_model);
    EXPECT_FALSE(p.scale.all_hog_channels);
    EXPECT_FALSE(p.preimage_options.projection.adaptive_confidence);
    EXPECT_FALSE(p.box_previous_scale);
    EXPECT_FALSE(p.scale.interior_cells);
    EXPECT_FALSE(p.scale.linear_resampling);
    // The default JSON lists every key and parses back to the same values.
    const auto defaults = nlohmann::json::parse(OtrDefaultParametersJson());
    EXPECT_EQ(defaults.size(),
              168u);  // 100 + the pre-image's 14 + the segmentation's 7 + issue 12's 6 +
                      // issue 17's learning mask 4, snapshots 2, item 5's 3 and the rest's 11
                      // + issue 16's lost-model restart 1, projection closing 1, the ICP's
                      // weak-direction prior 1 and its model coverage 1, the
                      // re-detection's depth gate 1, the response cue's histogram freeze 1,
                      // the foreground depth histogram's motion 3, the box shape's bound 1, the
                      // tracked box's depth check 1, the snapshots' wait for the history 1
                      // the recovery at the target's depth 1 and the model's loss rule 1
                      // and its reach in depth and the reach's growth 2, and the
                      // recovery's need of that reach 1, and the linear depth bins 1, and
                      // the adopted snapshot that leaves the set 1, and OpenCV's DSST
                      // samples (interior cells, bilinear) 2
    EXPECT_EQ(ToJson(ParseOtrParameters(OtrDefaultParametersJson())), OtrDefaultParametersJson());
}

// One key, several readers: the tracker gives every component the same value.
TEST(OtrParameters, ASharedKeyReachesEveryComponentThatReadsIt) {
    const OtrParameters p = WithSharedValues(ParseOtrParameters(
        R"({"depth_min_mm": 250, "surfel_stable_confidence": 4, "surfel_max_splat_px": 3})"));
    EXPECT_FLOAT_EQ(p.segmentation.depth_min_mm, 250.0f);
    EXPECT_FLOAT_EQ(p.occluder.min_depth_mm, 250.0f);
    EXPECT_FLOAT_EQ(p.preimage_options.depth.min_depth_m, 0.25f);
    EXPECT_FLOAT_EQ(p.preimage_options.fusion.stable_confidence, 4.0f);
    EXPECT_FLOAT_EQ(p.preimage_options.icp.min_confidence, 4.0f);
    EXPECT_FLOAT_EQ(p.preimage_options.projection.min_confidence, 4.0f);
    EXPECT_EQ(p.preimage_options.icp.max_splat_px, 3);
    EXPECT_EQ(p.preimage_options.fusion.max_splat_px, 3);
}

// The pre-image's backends are chosen by name; a wrong name is refused with the choices.
TEST(OtrParameters, BackendNamesReachThePreimage) {
    const OtrParameters ours = WithSharedValues(ParseOtrParameters("{}"));
    EXPECT_EQ(ours.preimage_options.icp.backend, preimage::IcpBackend::kProjective);
    EXPECT_EQ(ours.preimage_options.depth.normal_backend,
              preimage::NormalBackend::kCentralDifferences);
    const OtrParameters pcl = WithSharedValues(ParseOtrParameters(
        R"({"icp_backend": "pcl_gicp", "preimage_normals": "pcl_integral_image"})"));
    EXPECT_EQ(pcl.preimage_options.icp.backend, preimage::IcpBackend::kPclGicp);
    EXPECT_EQ(pcl.preimage_options.depth.normal_backend,
              preimage::NormalBackend::kPclIntegralImage);
    EXPECT_EQ(WithSharedValues(ParseOtrParameters(R"({"icp_backend": "pcl_point_to_plane"})"))
                  .preimage_options.icp.backend,
              preimage::IcpBackend::kPclPointToPlane);
    EXPECT_EQ(nlohmann::json::parse(ToJson(pcl))["icp_backend"], "pcl_gicp");
    const std::string error = ErrorOf(R"({"icp_backend": "gicp"})");
    EXPECT_NE(error.find("'icp_backend'"), std::string::npos) << error;
    EXPECT_NE(error.find("pcl_gicp"), std::string::npos) << error;
}

// A nested key lands in its component's struct and nowhere else.
TEST(OtrParameters, NestedKeysSetTheirComponentsFields) {
    const OtrParameters p = ParseOtrParameters(
        R"({"icp_iterations_coarse": 7, "icp_iterations_fine": 12, "occluder_margin_mm": 150,
            "icp_degenerate_eigenvalue_ratio": 0.25, "icp_min_model_coverage": 0.3,
            "redetection_needs_both_cues": false})");
    EXPECT_EQ(p.preimage_options.icp.iterations[2], 7);
    EXPECT_EQ(p.preimage_options.icp.iterations[1], 5);
    EXPECT_EQ(p.preimage_options.icp.iterations[0], 12);
    EXPECT_FLOAT_EQ(p.occluder.margin_mm, 150.0f);
    EXPECT_DOUBLE_EQ(p.preimage_options.icp.degenerate_eigenvalue_ratio, 0.25);
    EXPECT_FLOAT_EQ(p.preimage_options.icp.min_model_coverage, 0.3f);
    EXPECT_FALSE(p.presence.recovery_needs_both_cues);
    EXPECT_TRUE(p.presence.lost_needs_both_cues);
    const OtrParameters reference = ParseOtrParameters(
        R"({"class_prior_background": 1.6666666, "background_ring_box_sizes": 0.5,
            "foreground_from_mask": true, "depth_bg_total_regulariser": 0.2})");
    EXPECT_FLOAT_EQ(reference.segmentation.class_prior_background, 1.6666666f);
    EXPECT_FLOAT_EQ(reference.segmentation.background_ring_box_sizes, 0.5f);
    EXPECT_TRUE(reference.segmentation.foreground_from_mask);
    EXPECT_FLOAT_EQ(reference.segmentation.depth_bg_total_regulariser, 0.2f);
    EXPECT_NE(ErrorOf(R"({"class_prior_object": 0})").find("class_prior_object"),
              std::string::npos);
    const auto json = nlohmann::json::parse(ToJson(p));
    EXPECT_EQ(json["icp_iterations_coarse"], 7);
    EXPECT_EQ(json["icp_iterations_middle"], 5);
    EXPECT_EQ(json["occluder_margin_mm"], 150.0);
}

// The table's ranges are the parser's: the message names the key, the range and the value.
TEST(OtrParameters, OutOfRangeValuesNameTheRangeAndTheValue) {
    const std::pair<const char*, const char*> cases[] = {
        {R"({"filter_learning_rate": 2})",
         "'filter_learning_rate' for otr/otr must be in [0, 1], got 2"},
        {R"({"icp_max_normal_angle_deg": 0})",
         "'icp_max_normal_angle_deg' for otr/otr must be in (0, 90], got 0"},
        {R"({"scale_step": 1})", "'scale_step' for otr/otr must be > 1, got 1"},
        {R"({"icp_min_inliers": 5})", "'icp_min_inliers' for otr/otr must be >= 6, got 5"},
        {R"({"icp_degenerate_eigenvalue_ratio": 1})",
         "'icp_degenerate_eigenvalue_ratio' for otr/otr must be in [0, 1), got 1"},
        {R"({"icp_iterations_fine": 0})", "'icp_iterations_fine' for otr/otr must be >= 1, got 0"},
    };
    for (const auto& [json, message] : cases)
        EXPECT_EQ(ErrorOf(json), std::string("parameter ") + message) << json;
    // At the ends of a closed range.
    EXPECT_EQ(ErrorOf(R"({"filter_learning_rate": 0, "color_bins": 64})"), "");
    // What one range cannot say is still checked.
    EXPECT_NE(ErrorOf(R"({"admm_mu0": 30})").find("'admm_mu_max' for otr/otr must be >= admm_mu0"),
              std::string::npos);
}

TEST(OtrParameters, OverridesKeepTheOtherDefaults) {
    const OtrParameters p = ParseOtrParameters(R"({"scale_count": 17, "use_gray": false})");
    EXPECT_EQ(p.scale.scales, 17);
    EXPECT_FALSE(p.features.use_gray);
    EXPECT_TRUE(p.features.use_hog);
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
