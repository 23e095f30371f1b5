#include "OtrParameters.h"

#include <ParameterTable.h>

namespace rgbdbench::otr {

namespace {

using P = OtrParameters;
using trackers::ParameterField;
using trackers::ParameterTable;

const ParameterTable<P>& Table() {
    static const ParameterTable<P> table("otr/otr", {
        {"variant", &P::variant, "paper variant; only \"otr_3d_vs\" so far"},
        {"padding", &P::padding, "template side = mean(w,h) + padding*sqrt(wh)"},
        {"template_size_px", &P::template_size_px, "max template side after rescaling, px"},
        {"max_cell_px", &P::max_cell_px, "largest HOG cell, px"},
        {"cell_area_px", &P::cell_area_px, "target area per cell-size step, px^2"},
        {"label_sigma_cells", &P::label_sigma_cells, "desired output sigma, cells"},
        {"use_hog", &P::use_hog, "18 fHOG channels"},
        {"use_color_names", &P::use_color_names, "10 colour-names channels"},
        {"color_names_path", &P::color_names_path, "w2crs.txt; empty: none"},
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
        {"redetection_growth", &P::redetection_growth, "search region growth per lost frame"},
        {"redetection_max_factor", &P::redetection_max_factor, "largest search region factor"},
    });
    return table;
}

}  // namespace

OtrParameters ParseOtrParameters(const std::string& json) {
    const auto& t = Table();
    P p = t.Parse(json, P{});
    t.Require(p.variant == "otr_3d_vs", "variant", "\"otr_3d_vs\" (the only variant so far)");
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
    t.Require(p.redetection_growth >= 1, "redetection_growth", ">= 1");
    t.Require(p.redetection_max_factor >= 1, "redetection_max_factor", ">= 1");
    return p;
}

std::string ToJson(const OtrParameters& p) { return Table().ToJson(p); }

const char* OtrDefaultParametersJson() {
    static const std::string json = ToJson(OtrParameters{});
    return json.c_str();
}

}  // namespace rgbdbench::otr
