#include "OtrParameters.h"

#include <ParameterTable.h>

namespace rgbdbench::otr {

namespace {

using P = OtrParameters;
using preimage::PreimageOptions;
using trackers::MemberPath;
using trackers::ParameterTable;
using trackers::Range;

// The JSON key of each parameter, where it lives, what it means and which values it takes.
ParameterTable<P> BuildTable() {
    const Range rate = Range::UnitInterval();
    const Range positive = Range::Above(0);
    const Range non_negative = Range::AtLeast(0);
    auto feature = [](auto member) { return MemberPath<P>(&P::features, member); };
    auto admm = [](auto member) { return MemberPath<P>(&P::admm, member); };
    auto scale = [](auto member) { return MemberPath<P>(&P::scale, member); };
    auto seg = [](auto member) { return MemberPath<P>(&P::segmentation, member); };
    auto mask = [](auto member) { return MemberPath<P>(&P::learning_mask, member); };
    auto presence = [](auto member) { return MemberPath<P>(&P::presence, member); };
    auto rules = [](auto member) { return MemberPath<P>(&P::rules, member); };
    auto occluder = [](auto member) { return MemberPath<P>(&P::occluder, member); };
    auto snapshot = [](auto member) { return MemberPath<P>(&P::snapshots, member); };
    auto redetection = [](auto member) { return MemberPath<P>(&P::redetection, member); };
    auto pre = [](auto member) { return MemberPath<P>(&P::preimage_options, member); };
    auto depth = [](auto member) {
        return MemberPath<P>(&P::preimage_options, &PreimageOptions::depth, member);
    };
    auto icp = [](auto member) {
        return MemberPath<P>(&P::preimage_options, &PreimageOptions::icp, member);
    };
    auto icp_iterations = [](int level) {
        return trackers::FieldRef<P, int>(std::function<int&(P&)>(
            [level](P& p) -> int& { return p.preimage_options.icp.iterations[level]; }));
    };
    auto fusion = [](auto member) {
        return MemberPath<P>(&P::preimage_options, &PreimageOptions::fusion, member);
    };
    auto projection = [](auto member) {
        return MemberPath<P>(&P::preimage_options, &PreimageOptions::projection, member);
    };
    using preimage::DepthPreprocessingOptions;
    using preimage::FusionOptions;
    using preimage::IcpOptions;
    using preimage::ProjectionOptions;
    using preimage::PruningOptions;
    auto pruning = [](auto member) {
        return MemberPath<P>(&P::preimage_options, &PreimageOptions::pruning, member);
    };

    return ParameterTable<P>(
        "otr/otr",
        {
            {"preimage", &P::preimage, "3D pre-image (OTR-VS); false: OTR-3D-VS"},
            {"view_specific", &P::view_specific, "view-specific snapshots (OTR); false: OTR-VS"},
            {"padding", &P::padding, "template side = mean(w,h) + padding*sqrt(wh)", non_negative},
            {"template_size_px", &P::template_size_px, "max template side after rescaling, px",
             Range::AtLeast(16)},
            {"max_cell_px", &P::max_cell_px, "largest HOG cell, px", Range::AtLeast(1)},
            {"cell_area_px", &P::cell_area_px, "target area per cell-size step, px^2",
             Range::AtLeast(1)},
            {"label_sigma_cells", &P::label_sigma_cells, "desired output sigma, cells", positive},
            {"use_hog", feature(&FeatureOptions::use_hog), "18 fHOG channels"},
            {"use_color_names", feature(&FeatureOptions::use_color_names),
             "10 color-names channels"},
            {"color_names_path", &P::color_names_path, "w2crs.txt table; empty: the built-in one"},
            {"use_gray", feature(&FeatureOptions::use_gray), "gray channel"},
            {"use_depth_channel", feature(&FeatureOptions::use_depth),
             "depth feature channel (extension)"},
            {"depth_channel_range_mm", feature(&FeatureOptions::depth_range_mm),
             "depth channel scale, mm", positive},
            {"admm_lambda", admm(&AdmmOptions::lambda), "filter regulariser", positive},
            {"admm_mu0", admm(&AdmmOptions::mu0), "initial ADMM penalty", positive},
            {"admm_beta", admm(&AdmmOptions::beta), "ADMM penalty growth", Range::AtLeast(1)},
            {"admm_mu_max", admm(&AdmmOptions::mu_max), "ADMM penalty cap (>= admm_mu0)", positive},
            {"admm_iterations", admm(&AdmmOptions::iterations), "ADMM iterations", non_negative},
            {"filter_learning_rate", &P::filter_learning_rate, "filter EMA rate", rate},
            {"channel_weight_learning_rate", &P::channel_weight_learning_rate, "weights EMA rate",
             rate},
            {"channel_detection_reliability", &P::channel_detection_reliability,
             "weights times the detection term 1 - max2/max1 (reference code)"},
            {"use_segmentation_mask", mask(&LearningMaskOptions::use_segmentation),
             "segmentation as learning mask"},
            {"mask_min_area_ratio", mask(&LearningMaskOptions::min_area_ratio),
             "mask/box below this: box mask", rate},
            {"mask_clip_projection_to_box", mask(&LearningMaskOptions::clip_projection_to_box),
             "the projection as learning mask is cut to the box (ours; false: the reference's)"},
            {"mask_resampling",
             trackers::NamedChoice<P>{mask(&LearningMaskOptions::resampling),
                                      {{"area", LearningMaskOptions::kArea},
                                       {"nearest", LearningMaskOptions::kNearest}}},
             "mask to filter grid: \"nearest\" the cell's centre pixel (reference), \"area\" "
             "over half the cell (ours)"},
            {"mask_dilation_cells", mask(&LearningMaskOptions::dilation_cells),
             "learning mask dilated by a disk of this radius, cells (reference: 1; ours: 0)",
             Range::Closed(0, 8)},
            {"foreground_from_projection", &P::foreground_from_projection,
             "with foreground_from_mask: fg histograms from the projection when it is the "
             "learning mask (reference: true)"},
            {"scale_count", scale(&ScaleOptions::scales), "DSST scales (odd)", Range::AtLeast(1)},
            {"scale_step", scale(&ScaleOptions::step), "DSST scale step", Range::Above(1)},
            {"scale_sigma_factor", scale(&ScaleOptions::sigma_factor), "DSST label sigma factor",
             positive},
            {"scale_model_max_area_px", scale(&ScaleOptions::model_max_area_px),
             "DSST model area, px^2", Range::AtLeast(64)},
            {"scale_learning_rate", scale(&ScaleOptions::learning_rate), "DSST EMA rate", rate},
            {"scale_lambda", scale(&ScaleOptions::lambda), "DSST regulariser", positive},
            {"scale_cell_px", scale(&ScaleOptions::cell_px), "DSST HOG cell, px",
             Range::AtLeast(1)},
            {"scale_square_model", scale(&ScaleOptions::square_model),
             "DSST samples on a square of the padded template's side (reference: true)"},
            {"scale_all_hog_channels", scale(&ScaleOptions::all_hog_channels),
             "DSST with all 31 fHOG channels, not the 18 sensitive ones (reference: true)"},
            {"scale_interior_cells", scale(&ScaleOptions::interior_cells),
             "DSST samples leave out the outer ring of HOG cells (OpenCV's CSRT zeroes it but for "
             "a truncation channel)"},
            {"scale_linear_resampling", scale(&ScaleOptions::linear_resampling),
             "DSST samples resized bilinearly, not by area (OpenCV's CSRT: true)"},
            {"color_bins", seg(&SegmentationOptions::color_bins), "HSV bins per channel",
             Range::Closed(1, 64)},
            {"color_learning_rate", seg(&SegmentationOptions::color_learning_rate),
             "color histogram EMA rate", rate},
            {"use_depth_prior", seg(&SegmentationOptions::use_depth),
             "depth prior in segmentation"},
            {"depth_bins", seg(&SegmentationOptions::depth_bins), "depth histogram bins",
             Range::AtLeast(1)},
            {"depth_bin_mm", seg(&SegmentationOptions::depth_bin_mm), "depth bin width, mm",
             positive},
            {"depth_min_mm", seg(&SegmentationOptions::depth_min_mm),
             "smaller depth is missing (segmentation, occluder cue, pre-image), mm", non_negative},
            {"depth_fg_window_sigma_bins", seg(&SegmentationOptions::depth_fg_window_sigma_bins),
             "fg depth window, bins", positive},
            {"depth_fg_learning_rate", seg(&SegmentationOptions::depth_fg_learning_rate),
             "fg depth EMA rate", rate},
            {"depth_bg_learning_rate", seg(&SegmentationOptions::depth_bg_learning_rate),
             "bg depth EMA rate", rate},
            {"depth_fg_follows_motion", seg(&SegmentationOptions::depth_fg_follows_motion),
             "the fg depth histogram is shifted by its peak's motion per update (ours; "
             "reference: false)"},
            {"depth_fg_max_motion_bins", seg(&SegmentationOptions::depth_fg_max_motion_bins),
             "depth_fg_follows_motion: a larger change of the peak in one update is not the "
             "target's motion and restarts it from zero, bins",
             non_negative},
            {"depth_fg_min_depth_fraction", seg(&SegmentationOptions::depth_fg_min_depth_fraction),
             "depth_fg_follows_motion: an update whose fg has depth on fewer of its pixels "
             "measures no motion and restarts it",
             rate},
            {"depth_soft_bins", seg(&SegmentationOptions::depth_soft_bins),
             "a depth counts into, and reads, the two bins whose centres it lies between, "
             "linearly weighted (ours; reference: false, one bin)"},
            {"histogram_regulariser", seg(&SegmentationOptions::histogram_regulariser),
             "added to normalised bins", non_negative},
            {"location_prior_min", seg(&SegmentationOptions::location_prior_min),
             "location prior clip, low (<= location_prior_max)", rate},
            {"location_prior_max", seg(&SegmentationOptions::location_prior_max),
             "location prior clip, high", rate},
            {"segmentation_area_px", seg(&SegmentationOptions::area_px), "MRF patch area, px^2",
             Range::AtLeast(16)},
            {"mrf_max_iterations", seg(&SegmentationOptions::mrf_max_iterations), "MRF iterations",
             non_negative},
            {"mrf_convergence", seg(&SegmentationOptions::mrf_convergence),
             "MRF log-likelihood change to stop", non_negative},
            {"class_prior_object", seg(&SegmentationOptions::class_prior_object),
             "object class prior p_o in the color posterior (reference: 0.375)", positive},
            {"class_prior_background", seg(&SegmentationOptions::class_prior_background),
             "background class prior p_b in the color posterior (reference: 1.667)", positive},
            {"kernel_radius_half_sizes", seg(&SegmentationOptions::kernel_radius_half_sizes),
             "location kernel radius, box half-sizes (reference: 1.414)", positive},
            {"background_ring_box_sizes", seg(&SegmentationOptions::background_ring_box_sizes),
             "bg color from this many box sizes around it; 0: whole patch (reference: 0.5)",
             non_negative},
            {"foreground_from_mask", seg(&SegmentationOptions::foreground_from_mask),
             "fg histograms from the mask in the box, not the box (reference: true)"},
            {"depth_fg_peak_regulariser", seg(&SegmentationOptions::depth_fg_peak_regulariser),
             "fg depth triangle at the mode, peak (reference: 0.02)", non_negative},
            {"depth_bg_total_regulariser", seg(&SegmentationOptions::depth_bg_total_regulariser),
             "bg depth even floor, total (reference: 0.2)", non_negative},
            {"use_presence_test", rules(&FrameRules::use_presence_test),
             "report absence when lost"},
            {"presence_history_frames", presence(&PresenceOptions::history_frames),
             "q_t history, frames", Range::AtLeast(1)},
            {"presence_ratio_threshold", presence(&PresenceOptions::ratio_threshold),
             "q_t below: response cue", non_negative},
            {"presence_area_ratio_threshold", presence(&PresenceOptions::area_ratio_threshold),
             "mask/box below: area cue", non_negative},
            {"presence_lost_needs_both_cues", presence(&PresenceOptions::lost_needs_both_cues),
             "lost only when both cues fire"},
            {"presence_history_includes_current",
             presence(&PresenceOptions::history_includes_current),
             "q_t's mean includes this frame's peak (reference: true)"},
            {"freeze_learning_on_area_cue", rules(&FrameRules::freeze_learning_on_area_cue),
             "no model update while the area cue fires"},
            {"freeze_learning_on_response_cue", rules(&FrameRules::freeze_learning_on_response_cue),
             "no model update while the response cue fires (ours)"},
            {"response_cue_freezes_histograms", rules(&FrameRules::response_cue_freezes_histograms),
             "with freeze_learning_on_response_cue: the histograms pause too (ours)"},
            {"use_occluder_cue", rules(&FrameRules::use_occluder_cue),
             "depth cue: something in front (ours)"},
            {"occluder_margin_mm", occluder(&OccluderOptions::margin_mm),
             "nearer than the target by this: in front of it, mm", non_negative},
            {"occluder_margin_growth_mm", occluder(&OccluderOptions::margin_growth_mm),
             "margin growth per frame without a refresh, mm", non_negative},
            {"occluder_reference_fraction", occluder(&OccluderOptions::reference_fraction),
             "reference depth from the box's centre, this side fraction", Range::LeftOpen(0, 1)},
            {"occluder_ratio_threshold", rules(&FrameRules::occluder_ratio_threshold),
             "box fraction in front above it: covered, no learning", rate},
            {"occluder_hidden_ratio", rules(&FrameRules::occluder_hidden_ratio),
             "box fraction in front above it: target hidden", rate},
            {"snapshot_aspect_threshold", snapshot(&ViewSnapshotOptions::aspect_threshold),
             "tau_rho: aspect change that stores a snapshot", non_negative},
            {"snapshot_evaluation_interval_frames",
             snapshot(&ViewSnapshotOptions::evaluation_interval_frames),
             "N_R: frames between snapshot evaluations", Range::AtLeast(1)},
            {"snapshot_max_count", snapshot(&ViewSnapshotOptions::max_count),
             "most snapshots kept (ours; 0: no limit)", non_negative},
            {"snapshot_near_copy_ratio", snapshot(&ViewSnapshotOptions::near_copy_ratio),
             "a kept snapshot peaking at this share of the current filter's on the view: not "
             "stored again (ours; 0: off)",
             non_negative},
            {"snapshot_own_reference", snapshot(&ViewSnapshotOptions::own_reference),
             "each filter's peak judged against its own typical peak, not the current "
             "filter's (ours)"},
            {"snapshot_current_weights", snapshot(&ViewSnapshotOptions::current_weights),
             "every filter scored with the current channel weights; an adopted snapshot keeps "
             "them (reference: true)"},
            {"snapshot_adoption_moves", snapshot(&ViewSnapshotOptions::adoption_moves),
             "an adopted snapshot leaves the set, so the filter learning from it is not "
             "compared with its frozen copy, and the region search also tries the current "
             "filter (ours)"},
            {"snapshot_takeover_needs_confidence", &P::snapshot_takeover_needs_confidence,
             "a snapshot replaces the current filter only on a confident frame (ours)"},
            {"snapshot_before_update", &P::snapshot_before_update,
             "a snapshot is the filter before this frame's update (reference); false: after "
             "(ours)"},
            {"snapshot_initial_aspect",
             trackers::NamedChoice<P>{
                 &P::snapshot_initial_aspect,
                 {{"projection", P::kInitialAspectProjection}, {"box", P::kInitialAspectBox}}},
             "rho_0: the initial box's aspect (reference) or the first projection's (ours)"},
            {"redetection_growth", redetection(&RedetectionOptions::growth),
             "alpha_s: search region growth per lost frame", Range::AtLeast(1)},
            {"redetection_max_factor", redetection(&RedetectionOptions::max_factor),
             "largest search region, template sides (ours; large: the whole image)",
             Range::AtLeast(1)},
            {"redetection_depth_scale", redetection(&RedetectionOptions::depth_ratio_scale),
             "re-detected scale from depth, D_0 / D_t (FuCoLoT); false: the last scale"},
            {"redetection_restarts_histograms", &P::redetection_restarts_histograms,
             "re-acquired: color and depth histograms start again from the box"},
            {"redetection_keeps_color_histograms", &P::redetection_keeps_color_histograms,
             "with redetection_restarts_histograms: only the depth ones start again "
             "(reference, adopted)"},
            {"redetection_uniform_channel_weights",
             redetection(&RedetectionOptions::uniform_channel_weights),
             "the region search weighs every channel 1/C, not by reliability (reference, adopted)"},
            {"redetection_snapshots_only", redetection(&RedetectionOptions::snapshots_only),
             "with snapshots, the region search tries only them, not the current filter "
             "(reference, adopted)"},
            {"snapshot_at_loss", &P::snapshot_at_loss,
             "a tracked target lost: the current filter joins the snapshots (reference, adopted)"},
            {"snapshot_at_loss_after_frames", &P::snapshot_at_loss_after_frames,
             "snapshot_at_loss only this many frames after a re-acquisition", non_negative},
            {"snapshot_min_history_frames", &P::snapshot_min_history_frames,
             "no snapshot is kept while the presence history holds fewer frames than this (or "
             "than presence_history_frames, if fewer) (ours)",
             non_negative},
            {"recovery_ratio_at_target_depth", rules(&FrameRules::recovery_ratio_at_target_depth),
             "a lost target is also found again where its segmented pixels (else its box "
             "centre) lie within occluder_margin_mm (not grown while lost) of its reference "
             "depth, uncovered, with the area cue passing and q at least this (below "
             "presence_ratio_threshold; ours; 0: off)",
             Range::Closed(0, 1)},
            {"lost_after_failed_fits", rules(&FrameRules::lost_after_failed_fits),
             "a tracked target is also lost when the response cue fires and the pre-image's "
             "fit failed on this many frames in a row since it was found (the model as the "
             "presence test's second witness beside the area cue; ours; 0: off; at any depth "
             "it loses PTB bag1's deforming bag, hence the depth condition below)",
             non_negative},
            {"lost_after_failed_fits_reach_mm", rules(&FrameRules::lost_after_failed_fits_reach_mm),
             "with lost_after_failed_fits: lost only when the median depth of the box's "
             "segmented pixels (else its centre's) lies more than this many mm, nearer or "
             "farther, from the depth the target was followed to (the reference depth, moved "
             "along on tracked frames by steps within this reach): a surface that appears in "
             "front of or behind the target, not the target moving in depth; never without "
             "depth there (ours; 0: at any depth; the reach also serves "
             "recovery_at_target_depth_needs_reach, which 0 turns off)",
             non_negative},
            {"lost_after_failed_fits_reach_growth_mm",
             rules(&FrameRules::lost_after_failed_fits_reach_growth_mm),
             "added to lost_after_failed_fits_reach_mm per frame on which the followed depth did "
             "not move (while lost, on every frame), mm (unused when that is 0)",
             non_negative},
            {"recovery_at_target_depth_needs_reach",
             rules(&FrameRules::recovery_at_target_depth_needs_reach),
             "with recovery_ratio_at_target_depth and lost_after_failed_fits_reach_mm > 0: that "
             "recovery also needs the place's segmented pixels within the target's reach of its "
             "followed depth (the reach growing by lost_after_failed_fits_reach_growth_mm per "
             "frame while lost; ours)"},
            {"redetection_needs_target_depth", rules(&FrameRules::redetection_needs_target_depth),
             "a lost target is not found again farther than its reference depth plus the "
             "occluder margin (ours)"},
            {"tracked_behind",
             trackers::NamedChoice<P>{rules(&FrameRules::tracked_behind),
                                      {{"ignored", FrameRules::kTrackedBehindIgnored},
                                       {"not_confident", FrameRules::kTrackedBehindNotConfident},
                                       {"lost", FrameRules::kTrackedBehindLost}}},
             "a tracked box farther than the target's reference depth plus the occluder margin: "
             "\"ignored\", \"not_confident\" (keeps no view, no reference depth), or \"lost\" "
             "(ours)"},
            {"redetection_needs_both_cues", presence(&PresenceOptions::recovery_needs_both_cues),
             "re-acquire only when both presence cues pass"},
            {"preimage_bilateral_sigma_space_px",
             depth(&DepthPreprocessingOptions::bilateral_sigma_space_px),
             "depth bilateral spatial sigma, px", positive},
            {"preimage_bilateral_sigma_depth_m",
             depth(&DepthPreprocessingOptions::bilateral_sigma_depth_m),
             "depth bilateral range sigma, m", positive},
            {"preimage_bilateral_radius_px", depth(&DepthPreprocessingOptions::bilateral_radius_px),
             "depth bilateral radius, px; 0: off", Range::Closed(0, 20)},
            {"preimage_normal_max_depth_jump_m",
             depth(&DepthPreprocessingOptions::max_depth_jump_m),
             "no normal across a larger depth step, m", positive},
            {"preimage_crop_margin_px", pre(&PreimageOptions::crop_margin_px),
             "crop margin around the model's predicted box, px", non_negative},
            {"preimage_max_depth_from_median_m", pre(&PreimageOptions::max_depth_from_median_m),
             "masked pixels farther from the median depth are background, m", positive},
            {"preimage_normals", &P::preimage_normals,
             "depth normals: ours (central differences) or PCL's integral-image estimation",
             Range::OneOf({"central_differences", "pcl_integral_image"})},
            {"preimage_pcl_normal_smoothing_px",
             depth(&DepthPreprocessingOptions::pcl_normal_smoothing_px),
             "PCL normals: smoothing window at the finest level, px", Range::Above(2)},
            {"preimage_pcl_max_depth_change_factor",
             depth(&DepthPreprocessingOptions::pcl_max_depth_change_factor),
             "PCL normals: none across a depth jump above this * depth", positive},
            {"icp_backend", &P::icp_backend,
             "registration: ours (projective, point-to-plane) or PCL's (k-d tree ICP with "
             "normals, GICP); every one judged by the same fit test",
             Range::OneOf({"projective", "pcl_point_to_plane", "pcl_gicp"})},
            {"icp_pcl_max_points", icp(&IcpOptions::pcl_max_points),
             "PCL backends: points per cloud at most", Range::AtLeast(6)},
            {"icp_pcl_max_iterations", icp(&IcpOptions::pcl_max_iterations),
             "PCL backends: iteration limit", Range::AtLeast(1)},
            {"icp_pyramid_levels", depth(&DepthPreprocessingOptions::pyramid_levels),
             "ICP pyramid levels", Range::Closed(1, 3)},
            {"icp_iterations_coarse", icp_iterations(2), "ICP iterations, coarsest level",
             non_negative},
            {"icp_iterations_middle", icp_iterations(1), "ICP iterations, middle level",
             non_negative},
            {"icp_iterations_fine", icp_iterations(0), "ICP iterations, finest level",
             Range::AtLeast(1)},
            {"icp_max_distance_m", icp(&IcpOptions::max_distance_m), "ICP inlier distance, m",
             positive},
            {"icp_max_normal_angle_deg", icp(&IcpOptions::max_normal_angle_deg),
             "ICP inlier normal angle, deg", Range::LeftOpen(0, 90)},
            {"icp_use_photometric", icp(&IcpOptions::use_photometric),
             "add the photometric ICP term"},
            {"icp_geometric_weight", icp(&IcpOptions::geometric_weight),
             "geometric (m) vs photometric (gray) weight", positive},
            {"icp_error_threshold", icp(&IcpOptions::error_threshold),
             "tau_ICP on sqrt(sum r^2)/N, m", positive},
            {"icp_min_inliers", icp(&IcpOptions::min_inliers),
             "fewer ICP inliers fail the fit (a pose has 6 unknowns)", Range::AtLeast(6)},
            {"icp_min_inlier_ratio", icp(&IcpOptions::min_inlier_ratio),
             "inliers / associated points below fail the fit", rate},
            {"icp_min_model_coverage", icp(&IcpOptions::min_model_coverage),
             "inliers / the model's drawn pixels below fail the fit, e.g. a model held on an "
             "occluder (ours); 0: no test",
             rate},
            {"icp_min_inliers_kept", icp(&IcpOptions::min_inliers_kept),
             "a step keeping fewer of the inliers is undone", rate},
            {"icp_fine_stride_px", icp(&IcpOptions::fine_stride_px),
             "pixel stride at the finest ICP level", Range::Closed(1, 8)},
            {"icp_convergence_m", icp(&IcpOptions::convergence_m),
             "ICP level stops below this step, m", non_negative},
            {"icp_convergence_rad", icp(&IcpOptions::convergence_rad), "... and this rotation, rad",
             non_negative},
            {"icp_degenerate_eigenvalue_ratio", icp(&IcpOptions::degenerate_eigenvalue_ratio),
             "directions of the ICP system (about the inliers' centroid) weaker than this times "
             "the strongest move to a prediction, e.g. along a flat face (ours); 0: plain LDLT",
             Range::RightOpen(0, 1)},
            {"icp_degenerate_prior_pixel_weighted",
             icp(&IcpOptions::degenerate_prior_pixel_weighted),
             "those weak directions move to the prediction with the visible surfels weighted by "
             "image area (ours); false: they take no step (the unweighted start)"},
            {"surfel_max_splat_px", icp(&IcpOptions::max_splat_px),
             "largest rendered surfel radius (ICP and fusion), px", Range::Closed(0, 8)},
            {"preimage_keep_failed_icp_pose", pre(&PreimageOptions::keep_failed_icp_pose),
             "a failed fit keeps ICP's pose (Co-Fusion's); false: the prediction (ours)"},
            {"preimage_restart_after_failures", pre(&PreimageOptions::restart_after_failures),
             "failed fits in a row before an outgrown model restarts (0: never)", non_negative},
            {"preimage_restart_min_pixels_per_surfel",
             pre(&PreimageOptions::restart_min_pixels_per_surfel),
             "outgrown: target depth pixels per model surfel above this", non_negative},
            {"preimage_restart_below_segmentation_agreement",
             pre(&PreimageOptions::restart_below_segmentation_agreement),
             "lost: a failing model whose projection agrees with the segmentation less than "
             "this restarts too (0: off)",
             Range::Closed(0, 1)},
            {"fusion_search_radius_px", fusion(&FusionOptions::search_radius_px),
             "fusion match search radius, px", non_negative},
            {"fusion_max_depth_delta_m", fusion(&FusionOptions::max_depth_delta_m),
             "fusion match |dz|, m", positive},
            {"fusion_max_normal_angle_deg", fusion(&FusionOptions::max_normal_angle_deg),
             "fusion match normal angle, deg", Range::LeftOpen(0, 180)},
            {"fusion_confidence_sigma", fusion(&FusionOptions::confidence_sigma),
             "radial confidence weight sigma", positive},
            {"fusion_min_abs_normal_z", fusion(&FusionOptions::min_abs_normal_z),
             "radius |n_z| floor", Range::LeftOpen(0, 1)},
            {"fusion_growth_radius_px", fusion(&FusionOptions::growth_radius_px),
             "new surfels only this near the model, px", non_negative},
            {"fusion_skip_occupied", fusion(&FusionOptions::skip_occupied),
             "a pixel over a depth-matching surfel with another normal adds none (ours)"},
            {"pruning_remove_after_misses", pruning(&PruningOptions::remove_after_misses),
             "contradicted fitted frames in a row that remove a surfel (0: never)", non_negative},
            {"pruning_miss_depth_tolerance_m", pruning(&PruningOptions::miss_depth_tolerance_m),
             "a measured surface this far behind a surfel contradicts it, m", positive},
            {"pruning_max_surfels", pruning(&PruningOptions::max_surfels),
             "the model's surfel budget (0: unlimited)", non_negative},
            {"surfel_stable_confidence", fusion(&FusionOptions::stable_confidence),
             "confidence of stable surfels (fusion, ICP, projection)", positive},
            {"surfel_clean_after_frames", fusion(&FusionOptions::clean_after_frames),
             "unstable surfels not updated this long are removed", Range::AtLeast(1)},
            {"projection_dilation_px", projection(&ProjectionOptions::dilation_px),
             "projected mask dilation, px", Range::AtLeast(1)},
            {"projection_closing", projection(&ProjectionOptions::closing),
             "erode the projected mask after its dilation (a closing: the outline does not grow)"},
            {"projection_min_area_px", pre(&PreimageOptions::min_mask_area_px),
             "smaller projected masks are not learnt from, px", non_negative},
            {"box_previous_scale", &P::box_previous_scale,
             "the reported box has the scale before this frame's estimate (reference: true)"},
            {"box_from_model",
             trackers::NamedChoice<P>{&P::box_from_model,
                                      {{"off", P::kBoxFromFilter},
                                       {"size", P::kBoxSizeFromModel},
                                       {"box", P::kBoxFromModel},
                                       {"shape", P::kBoxShapeFromModel}}},
             "reported box: \"off\" the filter's; when the fit passed \"size\" the projection's "
             "size at the filter's centre, \"box\" the projection's box; \"shape\" on every "
             "frame the filter's box scaled per axis by the projection's change against the "
             "filter's scale change, updated when the fit passed (ours)"},
            {"box_shape_max_change", &P::box_shape_max_change,
             "box_from_model \"shape\": each axis' factor stays within [1/this, this]",
             Range::AtLeast(1)},
            {"projection_adaptive_confidence", projection(&ProjectionOptions::adaptive_confidence),
             "Co-Fusion's projection threshold, rising to the image-averaged confidence "
             "(reference: true); false: surfel_stable_confidence"},
            {"projection_adaptive_initial_confidence",
             projection(&ProjectionOptions::adaptive_initial_confidence),
             "the adaptive threshold's start (reference: 0.01)", non_negative},
            {"projection_adaptive_max_confidence",
             projection(&ProjectionOptions::adaptive_max_confidence),
             "the adaptive threshold's cap (reference: 9)", positive},
            {"projection_ratio_aspect_fit", projection(&ProjectionOptions::ratio_aspect_fit),
             "rho from the greedy 'ratio' box fit of the projection, not its min-max box "
             "(reference, adopted)"},
            {"projection_depth_tolerance_m", projection(&ProjectionOptions::depth_tolerance_m),
             "surfels whose pixel measures a surface this far away are not drawn, m; 0: all",
             non_negative},
            {"projection_min_depth_agreement", pre(&PreimageOptions::min_depth_agreement),
             "learn from the projection only if this share of its measured surfels agree", rate},
            {"projection_min_segmentation_agreement",
             pre(&PreimageOptions::min_segmentation_agreement),
             "... and only if its IoU with the segmentation (in its box) is at least this", rate},
            {"export_model_path", &P::export_model_path,
             "PLY of the model at the end; empty: none"},
        });
}

const ParameterTable<P>& Table() {
    static const ParameterTable<P> table = BuildTable();
    return table;
}

}  // namespace

OtrParameters ParseOtrParameters(const std::string& json) {
    const auto& t = Table();
    const P p = t.Parse(json, P{});
    // What one field's range cannot say.
    t.Require(p.features.use_hog || p.features.use_gray || p.features.use_color_names ||
                  p.features.use_depth,
              "use_hog", "true when every other feature is off");
    t.Require(p.admm.mu_max >= p.admm.mu0, "admm_mu_max", ">= admm_mu0");
    t.Require(p.segmentation.location_prior_min <= p.segmentation.location_prior_max,
              "location_prior_min", "<= location_prior_max");
    t.Require(p.scale.scales % 2 == 1, "scale_count", "an odd number >= 1");
    t.Require(p.preimage || !p.view_specific, "view_specific",
              "false when 'preimage' is false (snapshots are stored on the pre-image's aspect "
              "ratio: OTR-3D-VS is {\"preimage\": false, \"view_specific\": false})");
    return p;
}

OtrParameters WithSharedValues(OtrParameters p) {
    p.occluder.min_depth_mm = p.segmentation.depth_min_mm;
    p.preimage_options.depth.min_depth_m = p.segmentation.depth_min_mm / 1000.0f;
    p.preimage_options.icp.min_confidence = p.preimage_options.fusion.stable_confidence;
    p.preimage_options.projection.min_confidence = p.preimage_options.fusion.stable_confidence;
    p.preimage_options.fusion.max_splat_px = p.preimage_options.icp.max_splat_px;
    p.preimage_options.icp.backend =
        p.icp_backend == "pcl_point_to_plane" ? preimage::IcpBackend::kPclPointToPlane
        : p.icp_backend == "pcl_gicp"         ? preimage::IcpBackend::kPclGicp
                                              : preimage::IcpBackend::kProjective;
    p.preimage_options.depth.normal_backend = p.preimage_normals == "pcl_integral_image"
                                                  ? preimage::NormalBackend::kPclIntegralImage
                                                  : preimage::NormalBackend::kCentralDifferences;
    return p;
}

std::string ToJson(const OtrParameters& p) { return Table().ToJson(p); }

const char* OtrDefaultParametersJson() {
    static const std::string json = ToJson(OtrParameters{});
    return json.c_str();
}

const char* OtrParameterSchemaJson() {
    static const std::string json = Table().SchemaJson(OtrParameters{});
    return json.c_str();
}

}  // namespace rgbdbench::otr
