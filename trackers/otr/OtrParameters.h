// Every parameter of the "otr" plugin's tracker, with the defaults of
// ../shared/docs/ALGORITHM.md sections 1-5 (each defined once, here), and its strict JSON face.
// The defaults are the paper's full OTR (preimage and view_specific both true).
#pragma once

#include <string>

namespace rgbdbench::otr {

struct OtrParameters {
    // The paper's variants (Table 3): OTR = preimage + view_specific; OTR-VS = preimage only;
    // OTR-3D-VS = neither. view_specific without preimage is refused: the snapshot rule needs
    // the pre-image's fit and its aspect ratio rho_t (the segmentation's box instead would be
    // a noisier variant of ours that the paper never evaluated).
    //
    // The 3D pre-image (section 4); false: the filter always learns with the colour + depth
    // segmentation, no ICP.
    bool preimage = true;
    // View-specific snapshot filters (section 5); false: one filter, and the re-detection
    // described below for view_specific false, exactly as before snapshots existed.
    bool view_specific = true;

    // Template (CSR-DCF).
    float padding = 3.0f;               // template side = mean(w, h) + padding * sqrt(w h)
    int template_size_px = 200;         // the template is rescaled to at most this side
    int max_cell_px = 4;                // cell = min(max_cell_px, max(1, ceil(w h / cell_area_px)))
    int cell_area_px = 400;
    float label_sigma_cells = 1.0f;     // desired Gaussian output

    // Features.
    bool use_hog = true;                // 18 contrast-sensitive fHOG channels
    bool use_color_names = true;        // 10 channels
    std::string color_names_path;       // a w2crs.txt table; empty: the built-in one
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
    // Multiply each channel's learning reliability by its detection reliability on the frame's
    // search (1 - second / first local maximum of its response, at least 0.5), as CSR-DCF's
    // and the OTR reference code do. Off: ALGORITHM.md's main text (learning term only); on
    // the rendered suite, three seeds, it changed OTR-3D-VS by at most 0.001 and costs 5%.
    bool channel_detection_reliability = false;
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
    // While the target is judged present but a cue fires, the frame is reported and the
    // filter, its channel weights, the scale model and the snapshots are not learnt from it.
    // The area cue: the reference implementation's rule (its tracker_update_flag; unlike the
    // reference, the depth histogram is still learnt, else a target approaching faster than
    // the histogram follows never regains its mask). The response cue (ours): the colour and
    // depth histograms pause too; off by default, see docs/configs.md for its effect.
    bool freeze_learning_on_area_cue = true;
    bool freeze_learning_on_response_cue = false;
    // The occluder cue (ours, core/OccluderCue.h): the fraction of the box nearer than the
    // target's reference depth by occluder_margin_mm, the margin grown by
    // occluder_margin_growth_mm per frame without a refresh. The reference is the median depth
    // of the segmented target in the box (else of the box's central
    // occluder_reference_fraction), refreshed on frames where the target is present and no
    // cue fires. Above occluder_ratio_threshold the box is covered: nothing is learnt from the
    // frame (filter, scale, snapshots, colour and depth histograms). Above
    // occluder_hidden_ratio the target is hidden: reported absent, and not found again there.
    // 1 turns hiding off; use_occluder_cue false the whole cue.
    bool use_occluder_cue = true;
    float occluder_margin_mm = 200.0f;
    float occluder_margin_growth_mm = 30.0f;
    float occluder_reference_fraction = 0.5f;
    float occluder_ratio_threshold = 0.3f;
    float occluder_hidden_ratio = 0.5f;

    // View-specific snapshots (view_specific only).
    float snapshot_aspect_threshold = 0.20f;      // tau_rho: |rho_0 - rho_t| above it stores one
    int snapshot_evaluation_interval_frames = 5;  // N_R: every snapshot is tried every N_R frames
    // Ours, not the paper's (0: no limit): a full set replaces the snapshot whose aspect is
    // nearest the newcomer's. Evaluation and re-detection cost grows with the set; the paper
    // reports ~4 per sequence on PTB, and every adopted snapshot also returns the filter it
    // replaced to the set.
    int snapshot_max_count = 10;

    // Re-detection while lost (FuCoLoT): candidate filters, zero-padded, are correlated
    // without a cosine window over a region centred at the last confident position and grown
    // by redetection_growth^k (alpha_s; k = frames since lost).
    //   view_specific: the candidates are the current filter and every snapshot; the region is
    //     clipped to the image and has no other bound (the image bounds its cost); the scale
    //     follows from depth, s = D_0 / D_t; the best filter is correlated once more, windowed,
    //     at that scale; and the filter that found the target becomes the current one.
    //   otherwise: the current filter only, over the square region of at most
    //     redetection_max_factor template regions (beyond the image: replicated border), at the
    //     last scale.
    float redetection_growth = 1.07f;
    float redetection_max_factor = 2.0f;  // not in ALGORITHM.md: our cap (view_specific false)
    // A lost target is found again only when the response cue passes (the reference
    // implementation's occlusion recovery); true: and the area cue too, the paper's "present
    // only if it passes both tests". The area cue alone never re-acquires: a search region
    // holds many background patches whose colour and depth fill the box.
    bool redetection_needs_both_cues = true;

    // Pre-image (ALGORITHM.md section 4). Depth pre-processing of the target's crop.
    float preimage_bilateral_sigma_space_px = 4.5f;
    float preimage_bilateral_sigma_depth_m = 0.03f;
    int preimage_bilateral_radius_px = 6;          // kernel 2 r + 1 (ours: Kintinuous' size)
    float preimage_normal_max_depth_jump_m = 0.05f;  // no normal across a larger z step (ours)
    int preimage_crop_margin_px = 16;              // crop = model's predicted box + this (ours)
    float preimage_max_depth_from_median_m = 0.5f;  // ours: farther masked pixels are background
    // Projective ICP, coarse-to-fine over a 3-level pyramid.
    int icp_pyramid_levels = 3;
    int icp_iterations_coarse = 4;
    int icp_iterations_middle = 5;
    int icp_iterations_fine = 10;
    float icp_max_distance_m = 0.10f;
    float icp_max_normal_angle_deg = 20.0f;
    bool icp_use_photometric = false;
    float icp_geometric_weight = 10.0f;   // geometric rows (m) vs photometric rows (gray 0..1)
    float icp_error_threshold = 5e-4f;    // tau_ICP on Co-Fusion's sqrt(sum r^2) / N
    int icp_min_inliers = 50;             // ours: fewer inliers fail the fit
    float icp_min_inlier_ratio = 0.5f;    // ours: inliers / associated points below fail it
    float icp_min_inliers_kept = 0.5f;    // ours: a step keeping fewer of the inliers is undone
    int icp_fine_stride_px = 2;           // ours: every k-th pixel and row at the finest level
    float icp_convergence_m = 1e-5f;      // a level stops when a step moves less than this ...
    float icp_convergence_rad = 1e-5f;    // ... and turns less than this
    // ours: 6x6 directions weaker than this times the strongest keep the prediction; 0 = LDLT
    float icp_degenerate_eigenvalue_ratio = 0.0f;
    int surfel_max_splat_px = 2;          // a rendered surfel covers up to this many pixels
    // ours: a model failing this many fits in a row while the data has outgrown it restarts
    int preimage_restart_after_failures = 10;
    float preimage_restart_min_pixels_per_surfel = 2.0f;  // ... and outgrown it by this ratio
    // Fusion of the aligned frame.
    int fusion_search_radius_px = 1;
    float fusion_max_depth_delta_m = 0.05f;
    float fusion_max_normal_angle_deg = 30.0f;
    float fusion_confidence_sigma = 0.6f;  // ElasticFusion's radial weight
    float fusion_min_abs_normal_z = 0.2f;  // radius = sqrt(2) z / f / max(|n_z|, this)
    int fusion_growth_radius_px = 12;      // ours: new surfels only this near the model's view
    float surfel_stable_confidence = 3.0f;  // stable surfels: ICP, projection
    int surfel_clean_after_frames = 20;
    // Projection to the learning mask.
    int projection_dilation_px = 7;
    int projection_min_area_px = 500;
    // Where to write the reconstructed target as PLY when the tracker ends (empty: nowhere).
    std::string export_model_path;
};

// defaults overridden by the JSON object text. Throws rgbdbench::BadParameters naming the key
// for an unknown key, a wrong type or an out-of-range value.
OtrParameters ParseOtrParameters(const std::string& json);
// Every parameter as a JSON object (the plugin's default_parameters for a default struct).
std::string ToJson(const OtrParameters& p);
// ToJson(OtrParameters{}), built once.
const char* OtrDefaultParametersJson();

}  // namespace rgbdbench::otr
