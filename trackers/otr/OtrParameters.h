// Every parameter of the "otr" plugin's tracker and its strict JSON face. Each parameter is
// declared once: the tracker's own ones below, each component's in the component's option
// struct (core/, preimage/), nested here with that struct's defaults; the JSON keys are flat
// (OtrParameters.cpp lists each key once with its meaning and range). The defaults are
// the paper's full OTR (docs/otr.md) (preimage and view_specific both true); the fields
// marked "ours" are not the paper's.
//
// A few keys set one value that several components read; the component fields they fill are
// not keys of their own (the tracker copies them, see OtrTracker.cpp):
//   depth_min_mm (segmentation.depth_min_mm)       -> occluder, pre-image depth (in metres);
//   surfel_stable_confidence (fusion.stable_confidence) -> ICP's and projection's
//                                                    min_confidence;
//   surfel_max_splat_px (icp.max_splat_px)         -> fusion.max_splat_px;
//   icp_backend, preimage_normals (names)          -> preimage_options.icp.backend,
//                                                    preimage_options.depth.normal_backend.
#pragma once

#include <string>

#include "FrameVerdict.h"
#include "core/CorrelationFilter.h"
#include "core/Features.h"
#include "core/LearningMask.h"
#include "core/OccluderCue.h"
#include "core/PresenceTest.h"
#include "core/Redetector.h"
#include "core/ScaleEstimator.h"
#include "core/Segmentation.h"
#include "core/ViewSnapshots.h"
#include "preimage/Preimage.h"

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
    // of RedetectionOptions for view_specific false.
    bool view_specific = true;

    // Template (CSR-DCF).
    float padding = 3.0f;        // template side = mean(w, h) + padding * sqrt(w h)
    int template_size_px = 200;  // the template is rescaled to at most this side
    int max_cell_px = 4;         // cell = min(max_cell_px, max(1, ceil(w h / cell_area_px)))
    int cell_area_px = 400;
    float label_sigma_cells = 1.0f;  // desired Gaussian output

    // Features (cell_px is the template's cell, set at Init).
    FeatureOptions features;
    std::string color_names_path;  // a w2crs.txt table; empty: the built-in one

    // Constrained filter learning (ADMM) and update.
    AdmmOptions admm;
    float filter_learning_rate = 0.03f;          // OTR's (CSR-DCF: 0.02)
    float channel_weight_learning_rate = 0.03f;  // EMA of the channel reliability weights
    // Multiply each channel's learning reliability by its detection reliability on the frame's
    // search (1 - second / first local maximum of its response, at least 0.5), as CSR-DCF's
    // and the OTR reference code do. Off: the paper's description (learning term only); on
    // the rendered suite, three seeds, it changed OTR-3D-VS by at most 0.001 and costs 5%.
    bool channel_detection_reliability = false;
    LearningMaskOptions learning_mask;  // the segmentation or projection as learning mask
    // With foreground_from_mask: on a frame whose learning mask is the projection, the
    // foreground histograms come from the projection inside the box, not the segmentation
    // (the authors').
    bool foreground_from_projection = false;

    ScaleOptions scale;                // DSST
    SegmentationOptions segmentation;  // colour + depth segmentation (CSR-rgbd++)
    PresenceOptions presence;          // q_t and the mask-area cue, the lost/recovery rules
    FrameRules rules;                  // presence test on/off, learning pauses, occluder cue
    OccluderOptions occluder;          // ours: what is in front of the target
    ViewSnapshotOptions snapshots;     // view_specific only
    // On an evaluation frame a snapshot that beats the current filter takes over only when
    // the frame's verdict with it is confident (present, no cue fired); else the current
    // filter's own localisation is judged. false: the best raw peak takes over, lost or not
    // (before issue 12).
    bool snapshot_takeover_needs_confidence = true;
    // A snapshot is the filter as it was before this frame's update (the authors' code copies
    // it before tracker_update); false: after it, so it has learnt the view that stored it (ours).
    // The authors' rule and the next are the defaults, measured (docs/otr-vs-reference.md, 3).
    bool snapshot_before_update = true;
    // rho_0, the aspect the first snapshot is measured from: kInitialAspectBox, the initial
    // box's w/h (the authors'), or kInitialAspectProjection, the first projection's (the
    // model's own box, as every later rho_t; ours).
    enum InitialAspect { kInitialAspectProjection = 0, kInitialAspectBox = 1 };
    int snapshot_initial_aspect = kInitialAspectBox;
    // The authors' snapshot at the loss: when a target tracked on the previous frame (not
    // just re-acquired) is lost, the current filter joins the snapshots
    // (rgbd_plugin_process_frame.m 97-110); false: snapshots only from the aspect rule (ours).
    // Adopted with the authors' re-detection (RedetectionOptions; docs/otr-vs-reference.md 6).
    bool snapshot_at_loss = true;
    // ... unless the loss comes within this many frames of a re-acquisition (the authors'
    // occlusion_frame_recovery_limit; rgbd_plugin_init.m 37).
    int snapshot_at_loss_after_frames = 5;
    // Ours: no snapshot is kept (by the aspect rule or at a loss) while the presence test's
    // history holds fewer than this many frames: a snapshot's typical peak is that history's
    // mean, and with own_reference an adopted snapshot rescales the history to it, so a mean
    // over a frame or two would set every later q_t's scale (0: no such wait; a history
    // shorter than this is waited for until full). Default: the presence history's length
    // (30), measured on the rendered suite (docs/results.md).
    int snapshot_min_history_frames = 30;
    RedetectionOptions redetection;  // while lost, every variant
    // Re-acquired: the color and depth histograms start again from the re-detected box (the
    // authors' code restarts the depth histograms only); false: they are kept.
    bool redetection_restarts_histograms = true;
    // With redetection_restarts_histograms: the colour histograms are kept and only the depth
    // ones start again (the authors', adopted: docs/otr-vs-reference.md section 6); false: both
    // start again (ours).
    bool redetection_keeps_color_histograms = true;
    preimage::PreimageOptions preimage_options;  // preimage only
    // Ours (issue 12): what the reported box takes from the model's projection on a frame whose
    // pre-image fit passed (the filter's own template and scale are never touched):
    //   kBoxFromFilter: nothing, the filter's box (it keeps the first box's aspect);
    //   kBoxSizeFromModel: the projection box's width and height, the filter's centre;
    //   kBoxFromModel: the projection's box itself;
    //   kBoxShapeFromModel: the filter's box, each axis scaled by the projection's change
    //     relative to the filter's scale change (ModelBoxShape.h); held while the fit fails.
    enum BoxSource {
        kBoxFromFilter = 0,
        kBoxSizeFromModel = 1,
        kBoxFromModel = 2,
        kBoxShapeFromModel = 3
    };
    int box_from_model = kBoxFromFilter;
    double box_shape_max_change = 4.0;  // kBoxShapeFromModel: each axis' factor in [1/x, x]
    // The authors' box lags the scale by a frame: tracker_process_frame.m reports the region at
    // the scale it started from and applies the new estimate to the next frame. false: the
    // box has this frame's scale (ours). The filter's own scale is the same either way.
    bool box_previous_scale = false;
    // The pre-image's registration and normals by name (preimage/ProjectiveIcp.h,
    // DepthPreprocessing.h): "projective" (ours), "pcl_point_to_plane", "pcl_gicp";
    // "central_differences" (ours), "pcl_integral_image".
    std::string icp_backend = "projective";
    std::string preimage_normals = "central_differences";

    // Where to write the reconstructed target as PLY when the tracker ends (empty: nowhere).
    std::string export_model_path;
};

// defaults overridden by the JSON object text. Throws rgbdbench::BadParameters naming the key
// for an unknown key, a wrong type or an out-of-range value.
OtrParameters ParseOtrParameters(const std::string& json);
// p with the values that one key sets for several components copied to all of them (see the
// top of this file); the tracker works with this.
OtrParameters WithSharedValues(OtrParameters p);
// Every parameter as a JSON object (the plugin's default_parameters for a default struct).
std::string ToJson(const OtrParameters& p);
// ToJson(OtrParameters{}), built once.
const char* OtrDefaultParametersJson();
// The parameter schema (plugin_abi.h) of every key: type, default, range, meaning; built once.
const char* OtrParameterSchemaJson();

}  // namespace rgbdbench::otr
