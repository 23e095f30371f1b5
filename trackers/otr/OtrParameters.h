// Every parameter of the "otr" plugin's tracker, with the defaults of
// ../shared/docs/ALGORITHM.md sections 1-3 (each defined once, here), and its strict JSON face.
#pragma once

#include <string>

namespace rgbdbench::otr {

struct OtrParameters {
    // Which of the paper's variants runs. Only "otr_3d_vs" (no pre-image, no view-specific
    // snapshots: CSR-DCF + colour/depth segmentation + presence test) exists so far.
    std::string variant = "otr_3d_vs";

    // Template (CSR-DCF).
    float padding = 3.0f;               // template side = mean(w, h) + padding * sqrt(w h)
    int template_size_px = 200;         // the template is rescaled to at most this side
    int max_cell_px = 4;                // cell = min(max_cell_px, max(1, ceil(w h / cell_area_px)))
    int cell_area_px = 400;
    float label_sigma_cells = 1.0f;     // desired Gaussian output

    // Features.
    bool use_hog = true;                // 18 contrast-sensitive fHOG channels
    bool use_color_names = true;        // 10 channels, needs color_names_path
    std::string color_names_path;       // w2crs.txt; empty: HOG + gray only (said once)
    bool use_gray = true;
    bool use_depth_channel = false;     // extension: (depth - centre depth) / range, +-0.5
    float depth_channel_range_mm = 1000.0f;

    // Constrained filter learning (ADMM) and update.
    float admm_lambda = 0.05f;
    float admm_mu0 = 5.0f;
    float admm_beta = 3.0f;
    float admm_mu_max = 20.0f;
    int admm_iterations = 4;
    float filter_learning_rate = 0.03f;          // OTR's (CSR-DCF: 0.02)
    float channel_weight_learning_rate = 0.03f;  // EMA of the channel reliability weights
    bool use_segmentation_mask = true;  // false: the box is the learning mask
    float mask_min_area_ratio = 0.05f;  // smaller masks fall back to the box (filter space)

    // DSST scale.
    int scale_count = 33;
    float scale_step = 1.02f;
    float scale_sigma_factor = 0.25f;
    float scale_model_max_area_px = 512.0f;
    float scale_learning_rate = 0.025f;
    float scale_lambda = 0.01f;
    int scale_cell_px = 4;

    // Colour + depth segmentation (CSR-rgbd++).
    int color_bins = 8;
    float color_learning_rate = 0.04f;
    bool use_depth_prior = true;
    int depth_bins = 101;
    float depth_bin_mm = 100.0f;
    float depth_min_mm = 100.0f;
    float depth_fg_window_sigma_bins = 3.3f;
    float depth_fg_learning_rate = 0.15f;
    float depth_bg_learning_rate = 0.15f;
    float histogram_regulariser = 1e-4f;
    float location_prior_min = 0.5f;
    float location_prior_max = 0.9f;
    float segmentation_area_px = 1000.0f;
    int mrf_max_iterations = 50;
    float mrf_convergence = 0.1f;

    // Presence test.
    bool use_presence_test = true;
    int presence_history_frames = 30;
    float presence_ratio_threshold = 0.67f;
    float presence_area_ratio_threshold = 0.11f;
    // true: lost only when both cues fire (ALGORITHM.md: "q_t < 0.67 and the mask-area cue
    // fires"); false: lost when either fires (the paper's "present only if it passes both").
    bool presence_lost_needs_both_cues = true;

    // Re-detection while lost (FuCoLoT-style, with the current filter only: OTR-3D-VS has no
    // snapshots): the filter, zero-padded, is correlated without a cosine window over a region
    // centred at the last confident position and grown by redetection_growth^k (k = frames
    // since lost), at most redetection_max_factor times the template region.
    float redetection_growth = 1.07f;
    float redetection_max_factor = 2.0f;  // not in ALGORITHM.md: our cap on the region
};

// defaults overridden by the JSON object text. Throws rgbdbench::BadParameters naming the key
// for an unknown key, a wrong type or an out-of-range value.
OtrParameters ParseOtrParameters(const std::string& json);
// Every parameter as a JSON object (the plugin's default_parameters for a default struct).
std::string ToJson(const OtrParameters& p);
// ToJson(OtrParameters{}), built once.
const char* OtrDefaultParametersJson();

}  // namespace rgbdbench::otr
