#include "OtrParameters.h"

#include <ParameterTable.h>

namespace rgbdbench::otr {

namespace {

using P = OtrParameters;
using trackers::ParameterField;
using trackers::ParameterTable;

const ParameterTable<P>& Table() {
    static const ParameterTable<P> table("otr/otr", {
        {"preimage", &P::preimage, "3D pre-image (OTR-VS); false: OTR-3D-VS"},
        {"view_specific", &P::view_specific, "view-specific snapshots (OTR); false: OTR-VS"},
        {"padding", &P::padding, "template side = mean(w,h) + padding*sqrt(wh)"},
        {"template_size_px", &P::template_size_px, "max template side after rescaling, px"},
        {"max_cell_px", &P::max_cell_px, "largest HOG cell, px"},
        {"cell_area_px", &P::cell_area_px, "target area per cell-size step, px^2"},
        {"label_sigma_cells", &P::label_sigma_cells, "desired output sigma, cells"},
        {"use_hog", &P::use_hog, "18 fHOG channels"},
        {"use_color_names", &P::use_color_names, "10 colour-names channels"},
        {"color_names_path", &P::color_names_path, "w2crs.txt table; empty: the built-in one"},
        {"use_gray", &P::use_gray, "gray channel"},
        {"use_depth_channel", &P::use_depth_channel, "depth feature channel (extension)"},
        {"depth_channel_range_mm", &P::depth_channel_range_mm, "depth channel scale, mm"},
        {"admm_lambda", &P::admm_lambda, "filter regulariser"},
        {"admm_mu0", &P::admm_mu0, "initial ADMM penalty"},
        {"admm_beta", &P::admm_beta, "ADMM penalty growth"},
        {"admm_mu_max", &P::admm_mu_max, "ADMM penalty cap"},
        {"admm_iterations", &P::admm_iterations, "ADMM iterations"},
        {"filter_learning_rate", &P::filter_learning_rate, "filter EMA rate"},
        {"channel_weight_learning_rate", &P::channel_weight_learning_rate, "weights EMA rate"},
        {"channel_detection_reliability", &P::channel_detection_reliability,
         "weights times the detection term 1 - max2/max1 (reference code)"},
        {"use_segmentation_mask", &P::use_segmentation_mask, "segmentation as learning mask"},
        {"mask_min_area_ratio", &P::mask_min_area_ratio, "mask/box below this: box mask"},
        {"scale_count", &P::scale_count, "DSST scales"},
        {"scale_step", &P::scale_step, "DSST scale step"},
        {"scale_sigma_factor", &P::scale_sigma_factor, "DSST label sigma factor"},
        {"scale_model_max_area_px", &P::scale_model_max_area_px, "DSST model area, px^2"},
        {"scale_learning_rate", &P::scale_learning_rate, "DSST EMA rate"},
        {"scale_lambda", &P::scale_lambda, "DSST regulariser"},
        {"scale_cell_px", &P::scale_cell_px, "DSST HOG cell, px"},
        {"color_bins", &P::color_bins, "HSV bins per channel"},
        {"color_learning_rate", &P::color_learning_rate, "colour histogram EMA rate"},
        {"use_depth_prior", &P::use_depth_prior, "depth prior in segmentation"},
        {"depth_bins", &P::depth_bins, "depth histogram bins"},
        {"depth_bin_mm", &P::depth_bin_mm, "depth bin width, mm"},
        {"depth_min_mm", &P::depth_min_mm, "smaller depth is missing, mm"},
        {"depth_fg_window_sigma_bins", &P::depth_fg_window_sigma_bins, "fg depth window, bins"},
        {"depth_fg_learning_rate", &P::depth_fg_learning_rate, "fg depth EMA rate"},
        {"depth_bg_learning_rate", &P::depth_bg_learning_rate, "bg depth EMA rate"},
        {"histogram_regulariser", &P::histogram_regulariser, "added to normalised bins"},
        {"location_prior_min", &P::location_prior_min, "location prior clip, low"},
        {"location_prior_max", &P::location_prior_max, "location prior clip, high"},
        {"segmentation_area_px", &P::segmentation_area_px, "MRF patch area, px^2"},
        {"mrf_max_iterations", &P::mrf_max_iterations, "MRF iterations"},
        {"mrf_convergence", &P::mrf_convergence, "MRF log-likelihood change to stop"},
        {"use_presence_test", &P::use_presence_test, "report absence when lost"},
        {"presence_history_frames", &P::presence_history_frames, "q_t history, frames"},
        {"presence_ratio_threshold", &P::presence_ratio_threshold, "q_t below: response cue"},
        {"presence_area_ratio_threshold", &P::presence_area_ratio_threshold,
         "mask/box below: area cue"},
        {"presence_lost_needs_both_cues", &P::presence_lost_needs_both_cues,
         "lost only when both cues fire"},
        {"freeze_learning_on_area_cue", &P::freeze_learning_on_area_cue,
         "no model update while the area cue fires"},
        {"freeze_learning_on_response_cue", &P::freeze_learning_on_response_cue,
         "no model update while the response cue fires (ours)"},
        {"use_occluder_cue", &P::use_occluder_cue, "depth cue: something in front (ours)"},
        {"occluder_margin_mm", &P::occluder_margin_mm,
         "nearer than the target by this: in front of it, mm"},
        {"occluder_margin_growth_mm", &P::occluder_margin_growth_mm,
         "margin growth per frame without a refresh, mm"},
        {"occluder_reference_fraction", &P::occluder_reference_fraction,
         "reference depth from the box's centre, this side fraction"},
        {"occluder_ratio_threshold", &P::occluder_ratio_threshold,
         "box fraction in front above it: covered, no learning"},
        {"occluder_hidden_ratio", &P::occluder_hidden_ratio,
         "box fraction in front above it: target hidden"},
        {"snapshot_aspect_threshold", &P::snapshot_aspect_threshold,
         "tau_rho: aspect change that stores a snapshot"},
        {"snapshot_evaluation_interval_frames", &P::snapshot_evaluation_interval_frames,
         "N_R: frames between snapshot evaluations"},
        {"snapshot_max_count", &P::snapshot_max_count, "most snapshots kept (ours; 0: no limit)"},
        {"redetection_growth", &P::redetection_growth,
         "alpha_s: search region growth per lost frame"},
        {"redetection_max_factor", &P::redetection_max_factor,
         "largest search region factor (view_specific false)"},
        {"redetection_needs_both_cues", &P::redetection_needs_both_cues,
         "re-acquire only when both presence cues pass"},
        {"preimage_bilateral_sigma_space_px", &P::preimage_bilateral_sigma_space_px,
         "depth bilateral spatial sigma, px"},
        {"preimage_bilateral_sigma_depth_m", &P::preimage_bilateral_sigma_depth_m,
         "depth bilateral range sigma, m"},
        {"preimage_bilateral_radius_px", &P::preimage_bilateral_radius_px,
         "depth bilateral radius, px; 0: off"},
        {"preimage_normal_max_depth_jump_m", &P::preimage_normal_max_depth_jump_m,
         "no normal across a larger depth step, m"},
        {"preimage_crop_margin_px", &P::preimage_crop_margin_px,
         "crop margin around the model's predicted box, px"},
        {"preimage_max_depth_from_median_m", &P::preimage_max_depth_from_median_m,
         "masked pixels farther from the median depth are background, m"},
        {"icp_pyramid_levels", &P::icp_pyramid_levels, "ICP pyramid levels (1-3)"},
        {"icp_iterations_coarse", &P::icp_iterations_coarse, "ICP iterations, coarsest level"},
        {"icp_iterations_middle", &P::icp_iterations_middle, "ICP iterations, middle level"},
        {"icp_iterations_fine", &P::icp_iterations_fine, "ICP iterations, finest level"},
        {"icp_max_distance_m", &P::icp_max_distance_m, "ICP inlier distance, m"},
        {"icp_max_normal_angle_deg", &P::icp_max_normal_angle_deg, "ICP inlier normal angle, deg"},
        {"icp_use_photometric", &P::icp_use_photometric, "add the photometric ICP term"},
        {"icp_geometric_weight", &P::icp_geometric_weight,
         "geometric (m) vs photometric (gray) weight"},
        {"icp_error_threshold", &P::icp_error_threshold, "tau_ICP on sqrt(sum r^2)/N, m"},
        {"icp_min_inliers", &P::icp_min_inliers, "fewer ICP inliers fail the fit"},
        {"icp_min_inlier_ratio", &P::icp_min_inlier_ratio,
         "inliers / associated points below fail the fit"},
        {"icp_min_inliers_kept", &P::icp_min_inliers_kept,
         "a step keeping fewer of the inliers is undone"},
        {"icp_fine_stride_px", &P::icp_fine_stride_px, "pixel stride at the finest ICP level"},
        {"icp_convergence_m", &P::icp_convergence_m, "ICP level stops below this step, m"},
        {"icp_convergence_rad", &P::icp_convergence_rad, "... and this rotation, rad"},
        {"icp_degenerate_eigenvalue_ratio", &P::icp_degenerate_eigenvalue_ratio,
         "weak 6x6 directions keep the prediction; 0: plain LDLT"},
        {"surfel_max_splat_px", &P::surfel_max_splat_px, "largest rendered surfel radius, px"},
        {"preimage_restart_after_failures", &P::preimage_restart_after_failures,
         "failed fits in a row before an outgrown model restarts (0: never)"},
        {"preimage_restart_min_pixels_per_surfel", &P::preimage_restart_min_pixels_per_surfel,
         "outgrown: target depth pixels per model surfel above this"},
        {"fusion_search_radius_px", &P::fusion_search_radius_px, "fusion match search radius, px"},
        {"fusion_max_depth_delta_m", &P::fusion_max_depth_delta_m, "fusion match |dz|, m"},
        {"fusion_max_normal_angle_deg", &P::fusion_max_normal_angle_deg,
         "fusion match normal angle, deg"},
        {"fusion_confidence_sigma", &P::fusion_confidence_sigma, "radial confidence weight sigma"},
        {"fusion_min_abs_normal_z", &P::fusion_min_abs_normal_z, "radius |n_z| floor"},
        {"fusion_growth_radius_px", &P::fusion_growth_radius_px,
         "new surfels only this near the model, px"},
        {"surfel_stable_confidence", &P::surfel_stable_confidence, "confidence of stable surfels"},
        {"surfel_clean_after_frames", &P::surfel_clean_after_frames,
         "unstable surfels not updated this long are removed"},
        {"projection_dilation_px", &P::projection_dilation_px, "projected mask dilation, px"},
        {"projection_min_area_px", &P::projection_min_area_px,
         "smaller projected masks are not learnt from, px"},
        {"export_model_path", &P::export_model_path, "PLY of the model at the end; empty: none"},
    });
    return table;
}

}  // namespace

OtrParameters ParseOtrParameters(const std::string& json) {
    const auto& t = Table();
    P p = t.Parse(json, P{});
    t.Require(p.padding >= 0, "padding", ">= 0");
    t.Require(p.template_size_px >= 16, "template_size_px", ">= 16");
    t.Require(p.max_cell_px >= 1, "max_cell_px", ">= 1");
    t.Require(p.cell_area_px >= 1, "cell_area_px", ">= 1");
    t.Require(p.label_sigma_cells > 0, "label_sigma_cells", "> 0");
    t.Require(p.use_hog || p.use_gray || p.use_color_names || p.use_depth_channel, "use_hog",
              "true when every other feature is off");
    t.Require(p.depth_channel_range_mm > 0, "depth_channel_range_mm", "> 0");
    t.Require(p.admm_lambda > 0, "admm_lambda", "> 0");
    t.Require(p.admm_mu0 > 0, "admm_mu0", "> 0");
    t.Require(p.admm_beta >= 1, "admm_beta", ">= 1");
    t.Require(p.admm_mu_max >= p.admm_mu0, "admm_mu_max", ">= admm_mu0");
    t.Require(p.admm_iterations >= 0, "admm_iterations", ">= 0");
    auto rate = [&](float v, const char* key) { t.Require(v >= 0 && v <= 1, key, "in [0, 1]"); };
    rate(p.filter_learning_rate, "filter_learning_rate");
    rate(p.channel_weight_learning_rate, "channel_weight_learning_rate");
    rate(p.mask_min_area_ratio, "mask_min_area_ratio");
    rate(p.scale_learning_rate, "scale_learning_rate");
    rate(p.color_learning_rate, "color_learning_rate");
    rate(p.depth_fg_learning_rate, "depth_fg_learning_rate");
    rate(p.depth_bg_learning_rate, "depth_bg_learning_rate");
    rate(p.location_prior_min, "location_prior_min");
    rate(p.location_prior_max, "location_prior_max");
    t.Require(p.location_prior_min <= p.location_prior_max, "location_prior_min",
              "<= location_prior_max");
    t.Require(p.scale_count >= 1 && p.scale_count % 2 == 1, "scale_count", "an odd number >= 1");
    t.Require(p.scale_step > 1, "scale_step", "> 1");
    t.Require(p.scale_sigma_factor > 0, "scale_sigma_factor", "> 0");
    t.Require(p.scale_model_max_area_px >= 64, "scale_model_max_area_px", ">= 64");
    t.Require(p.scale_lambda > 0, "scale_lambda", "> 0");
    t.Require(p.scale_cell_px >= 1, "scale_cell_px", ">= 1");
    t.Require(p.color_bins >= 1 && p.color_bins <= 64, "color_bins", "in [1, 64]");
    t.Require(p.depth_bins >= 1, "depth_bins", ">= 1");
    t.Require(p.depth_bin_mm > 0, "depth_bin_mm", "> 0");
    t.Require(p.depth_min_mm >= 0, "depth_min_mm", ">= 0");
    t.Require(p.depth_fg_window_sigma_bins > 0, "depth_fg_window_sigma_bins", "> 0");
    t.Require(p.histogram_regulariser >= 0, "histogram_regulariser", ">= 0");
    t.Require(p.segmentation_area_px >= 16, "segmentation_area_px", ">= 16");
    t.Require(p.mrf_max_iterations >= 0, "mrf_max_iterations", ">= 0");
    t.Require(p.mrf_convergence >= 0, "mrf_convergence", ">= 0");
    t.Require(p.presence_history_frames >= 1, "presence_history_frames", ">= 1");
    t.Require(p.presence_ratio_threshold >= 0, "presence_ratio_threshold", ">= 0");
    t.Require(p.presence_area_ratio_threshold >= 0, "presence_area_ratio_threshold", ">= 0");
    t.Require(p.occluder_margin_mm >= 0, "occluder_margin_mm", ">= 0");
    t.Require(p.occluder_margin_growth_mm >= 0, "occluder_margin_growth_mm", ">= 0");
    t.Require(p.occluder_hidden_ratio >= 0 && p.occluder_hidden_ratio <= 1,
              "occluder_hidden_ratio", "in [0, 1]");
    t.Require(p.occluder_reference_fraction > 0 && p.occluder_reference_fraction <= 1,
              "occluder_reference_fraction", "in (0, 1]");
    t.Require(p.occluder_ratio_threshold >= 0 && p.occluder_ratio_threshold <= 1,
              "occluder_ratio_threshold", "in [0, 1]");
    t.Require(p.redetection_growth >= 1, "redetection_growth", ">= 1");
    t.Require(p.redetection_max_factor >= 1, "redetection_max_factor", ">= 1");
    t.Require(p.preimage || !p.view_specific, "view_specific",
              "false when 'preimage' is false (snapshots are stored on the pre-image's aspect "
              "ratio: OTR-3D-VS is {\"preimage\": false, \"view_specific\": false})");
    t.Require(p.snapshot_aspect_threshold >= 0, "snapshot_aspect_threshold", ">= 0");
    t.Require(p.snapshot_evaluation_interval_frames >= 1, "snapshot_evaluation_interval_frames",
              ">= 1");
    t.Require(p.snapshot_max_count >= 0, "snapshot_max_count", ">= 0 (0: no limit)");
    t.Require(p.preimage_bilateral_sigma_space_px > 0, "preimage_bilateral_sigma_space_px", "> 0");
    t.Require(p.preimage_bilateral_sigma_depth_m > 0, "preimage_bilateral_sigma_depth_m", "> 0");
    t.Require(p.preimage_bilateral_radius_px >= 0 && p.preimage_bilateral_radius_px <= 20,
              "preimage_bilateral_radius_px", "in [0, 20]");
    t.Require(p.preimage_normal_max_depth_jump_m > 0, "preimage_normal_max_depth_jump_m", "> 0");
    t.Require(p.preimage_crop_margin_px >= 0, "preimage_crop_margin_px", ">= 0");
    t.Require(p.preimage_max_depth_from_median_m > 0, "preimage_max_depth_from_median_m", "> 0");
    t.Require(p.icp_pyramid_levels >= 1 && p.icp_pyramid_levels <= 3, "icp_pyramid_levels",
              "in [1, 3]");
    t.Require(p.icp_iterations_coarse >= 0, "icp_iterations_coarse", ">= 0");
    t.Require(p.icp_iterations_middle >= 0, "icp_iterations_middle", ">= 0");
    t.Require(p.icp_iterations_fine >= 1, "icp_iterations_fine", ">= 1");
    t.Require(p.icp_max_distance_m > 0, "icp_max_distance_m", "> 0");
    t.Require(p.icp_max_normal_angle_deg > 0 && p.icp_max_normal_angle_deg <= 90,
              "icp_max_normal_angle_deg", "in (0, 90]");
    t.Require(p.icp_geometric_weight > 0, "icp_geometric_weight", "> 0");
    t.Require(p.icp_error_threshold > 0, "icp_error_threshold", "> 0");
    t.Require(p.icp_min_inliers >= 6, "icp_min_inliers", ">= 6 (a pose has 6 unknowns)");
    rate(p.icp_min_inlier_ratio, "icp_min_inlier_ratio");
    rate(p.icp_min_inliers_kept, "icp_min_inliers_kept");
    t.Require(p.icp_fine_stride_px >= 1 && p.icp_fine_stride_px <= 8, "icp_fine_stride_px",
              "in [1, 8]");
    t.Require(p.icp_convergence_m >= 0, "icp_convergence_m", ">= 0");
    t.Require(p.icp_convergence_rad >= 0, "icp_convergence_rad", ">= 0");
    t.Require(p.icp_degenerate_eigenvalue_ratio >= 0 && p.icp_degenerate_eigenvalue_ratio < 1,
              "icp_degenerate_eigenvalue_ratio", "in [0, 1)");
    t.Require(p.surfel_max_splat_px >= 0 && p.surfel_max_splat_px <= 8, "surfel_max_splat_px",
              "in [0, 8]");
    t.Require(p.preimage_restart_after_failures >= 0, "preimage_restart_after_failures", ">= 0");
    t.Require(p.preimage_restart_min_pixels_per_surfel >= 0,
              "preimage_restart_min_pixels_per_surfel", ">= 0");
    t.Require(p.fusion_search_radius_px >= 0, "fusion_search_radius_px", ">= 0");
    t.Require(p.fusion_max_depth_delta_m > 0, "fusion_max_depth_delta_m", "> 0");
    t.Require(p.fusion_max_normal_angle_deg > 0 && p.fusion_max_normal_angle_deg <= 180,
              "fusion_max_normal_angle_deg", "in (0, 180]");
    t.Require(p.fusion_confidence_sigma > 0, "fusion_confidence_sigma", "> 0");
    t.Require(p.fusion_min_abs_normal_z > 0 && p.fusion_min_abs_normal_z <= 1,
              "fusion_min_abs_normal_z", "in (0, 1]");
    t.Require(p.fusion_growth_radius_px >= 0, "fusion_growth_radius_px", ">= 0");
    t.Require(p.surfel_stable_confidence > 0, "surfel_stable_confidence", "> 0");
    t.Require(p.surfel_clean_after_frames >= 1, "surfel_clean_after_frames", ">= 1");
    t.Require(p.projection_dilation_px >= 1, "projection_dilation_px", ">= 1");
    t.Require(p.projection_min_area_px >= 0, "projection_min_area_px", ">= 0");
    return p;
}

std::string ToJson(const OtrParameters& p) { return Table().ToJson(p); }

const char* OtrDefaultParametersJson() {
    static const std::string json = ToJson(OtrParameters{});
    return json.c_str();
}

}  // namespace rgbdbench::otr
