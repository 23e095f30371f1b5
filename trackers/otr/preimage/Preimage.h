// The OTR pre-image (Kart et al., CVPR 2019, section 3.2; docs/otr.md) as one
// per-frame step: predict the target's pose from the 2D tracker's position, align the surfel
// model to the masked depth by ICP, fuse the frame when the fit passed, and project the model
// back to a mask (for filter learning) and an aspect ratio (for view-specific snapshots).
#pragma once

#include <utility>
#include <vector>

#include <opencv2/core.hpp>

#include "DepthPreprocessing.h"
#include "ModelProjection.h"
#include "ModelPruning.h"
#include "PinholeCamera.h"
#include "ProjectiveIcp.h"
#include "SurfelFusion.h"
#include "SurfelModel.h"

namespace rgbdbench::preimage {

struct PreimageOptions {
    DepthPreprocessingOptions depth;
    IcpOptions icp;
    FusionOptions fusion;
    PruningOptions pruning;
    ProjectionOptions projection;
    // When the fit fails, the model keeps the pose ICP ended at (Co-Fusion's, as OTR's code
    // runs it) instead of the prediction (ours); either way nothing is fused.
    bool keep_failed_icp_pose = false;
    int min_mask_area_px = 500;  // a smaller projected mask is not used for learning
    // The projection is used for learning only when at least this share of its surfels with a
    // depth measurement agree with it (ProjectedMask::depth_agreement); 0 = no such test.
    float min_depth_agreement = 0.0f;
    // ... and only when its SegmentationAgreement (IoU with the segmentation inside the
    // segmentation's box) is at least this; below it the segmentation is learnt from (and the
    // frame's aspect ratio is not the projection's). 0 = no such test; 0.6 measured on the
    // rendered suite (docs/preimage.md).
    float min_segmentation_agreement = 0.6f;
    int crop_margin_px = 16;  // the frame is processed in the model's predicted box + this
    float max_depth_from_median_m = 0.5f;  // masked pixels farther from their median depth
                                           // are background, not target
    // A model that has failed to fit this many frames in a row while the target's masked depth
    // has more than restart_min_pixels_per_surfel times as many pixels as the model has
    // surfels is started again from the frame (a target first seen small and far never fits,
    // hence never grows; ours).
    int restart_after_failures = 10;
    float restart_min_pixels_per_surfel = 2.0f;
    // ... and a model that has failed as many fits in a row while its projection agrees with the
    // segmentation (SegmentationAgreement) less than this is lost (it drifted off a turning
    // target and the prediction cannot bring it back): it is started again too, whatever its
    // size (ours). 0 = only the outgrown rule; 0.5 measured on the rendered suite (docs/
    // preimage.md, "What was left, per sequence, and a lost model's restart").
    float restart_below_segmentation_agreement = 0.5f;
};

// Wall-clock milliseconds of the step's stages (for profiling; bench/OtrBench reports them).
struct PreimageStageMs {
    double prediction = 0, preprocessing = 0, icp = 0, fusion = 0, projection = 0;
};

// What one frame's step did.
struct PreimageStep {
    PreimageStageMs ms;
    IcpResult icp;
    bool fitted = false;     // ICP passed: the model was fused and its pose is this frame's
    bool restarted = false;  // the model was started again from this frame (not fitted)
    // fitted, the projected mask has more than min_mask_area_px and passes the quality tests
    // (min_depth_agreement, min_segmentation_agreement)
    bool mask_usable = false;
    float segmentation_agreement = 0;  // SegmentationAgreement(projection.mask, the mask)
    ProjectedMask projection;          // at the model's pose after the step (image coordinates)
    FusionStats fusion;
    PruningStats pruning;
    size_t surfel_count = 0;
};

// The median of values' first members (reordered in place; 0 when empty): PlainMedian the
// element at index n / 2 in order, WeightedMedian the first element, in order, at which the
// running sum of the second members (the weights) reaches half their total. Expected O(n).
float PlainMedian(std::vector<std::pair<float, double>>& values);
float WeightedMedian(std::vector<std::pair<float, double>>& values);

// model aligned to frame from predicted by options.backend (ours or PCL's, PclBackends.h);
// weak_prior: see AlignProjectiveIcp (PCL's backends do not use it).
IcpResult AlignModel(const FramePyramid& frame, const SurfelModel& model,
                     const Eigen::Isometry3f& predicted, const IcpOptions& options,
                     const Eigen::Isometry3f* weak_prior = nullptr);

class Preimage {
public:
    explicit Preimage(PreimageOptions options = {});

    // Starts a model from the pixels of mask (CV_8U, image size, non-zero = target) with depth.
    // depth_mm CV_16UC1 (0 = missing), rgb CV_8UC3 R,G,B. Returns false (and stays
    // uninitialised) when the mask holds too few measured pixels for ICP.
    bool Init(const cv::Mat& rgb, const cv::Mat& depth_mm, const PinholeCamera& camera,
              const cv::Mat& mask, int frame_index);

    // One frame: mask selects the target's pixels (the 2D segmentation), dcf_centre_px is the
    // 2D tracker's target centre in this frame. Uninitialised: returns a step that did nothing.
    PreimageStep Track(const cv::Mat& rgb, const cv::Mat& depth_mm, const PinholeCamera& camera,
                       const cv::Mat& mask, cv::Point2f dcf_centre_px, int frame_index);

    bool Initialised() const { return initialised_; }
    const SurfelModel& Model() const { return model_; }
    // rho_t: w/h of the last usable projected mask (the first frame's projection at Init).
    float AspectRatio() const { return aspect_; }
    // The confidence a surfel needs to be projected now (ProjectionOptions).
    float ProjectionThreshold() const { return projection_threshold_; }
    const PreimageOptions& Options() const { return options_; }

    // The pose the next Track starts ICP from: the previous rotation, and the translation that
    // puts the centre of the model's visible surfels on the ray of the 2D centre, with their
    // median depth at the median depth of the masked pixels (the previous pose where nothing
    // is measured).
    Eigen::Isometry3f PredictPose(const cv::Mat& depth_mm, const PinholeCamera& camera,
                                  const cv::Mat& mask, cv::Point2f dcf_centre_px) const;

private:
    // The model's bound after a fused frame (ModelPruning.h): target = the fused pixels, support
    // = where the segmentation decided.
    void Prune(const cv::Mat& depth_mm, const cv::Mat& target, const cv::Rect& support,
               const PinholeCamera& camera, PruningStats& stats);
    // PredictPose with the masked pixels' median depth z_m already known (0: none measured).
    // pixel_weighted: the visible centre weighs each surfel by its image area (the prior of the
    // ICP's weak directions, IcpOptions::degenerate_prior_pixel_weighted).
    Eigen::Isometry3f PredictPoseAt(const PinholeCamera& camera, float z_m,
                                    cv::Point2f dcf_centre_px, bool pixel_weighted = false) const;

    // The projection's options with this frame's confidence threshold.
    ProjectionOptions ProjectionNow() const;

    PreimageOptions options_;
    SurfelModel model_;
    // The projection's confidence threshold: min_confidence, or Co-Fusion's adaptive one.
    float projection_threshold_ = 0;
    int failures_ = 0;  // consecutive frames whose fit failed
    float aspect_ = 0;
    bool initialised_ = false;
};

}  // namespace rgbdbench::preimage
