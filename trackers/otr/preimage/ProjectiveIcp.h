// Aligning the surfel model to a frame: projective data association against the model rendered
// at the predicted pose, point-to-plane ICP with an optional photometric term, coarse to fine
// over the frame's pyramid, each step a 6x6 normal-equation solve (Eigen LDLT, or an eigen
// decomposition that moves the unconstrained directions to a prior instead).
#pragma once

#include <array>

#include "DepthPreprocessing.h"
#include "SurfelModel.h"

namespace rgbdbench::preimage {

// Which registration aligns the model to the frame (issue 12: PCL's beside ours). All of them
// are judged by the same test (ScoreAlignment) and start from the same prediction.
enum class IcpBackend {
    kProjective,       // ours: projective association, point-to-plane (+ photometric), pyramid
    kPclPointToPlane,  // pcl::IterativeClosestPointWithNormals (k-d tree association)
    kPclGicp,          // pcl::GeneralizedIterativeClosestPoint (plane-to-plane)
};

struct IcpOptions {
    IcpBackend backend = IcpBackend::kProjective;
    int pcl_max_points = 3000;    // PCL backends: each cloud subsampled to at most this many
    int pcl_max_iterations = 30;  // PCL backends: their own iteration limit
    std::array<int, 3> iterations = {10, 5,
                                     4};  // per level, finest first (coarse-to-fine: 4, 5, 10)
    float max_distance_m = 0.10f;         // inlier: frame point within this of its model point
    float max_normal_angle_deg = 20.0f;   // and normals within this angle
    bool use_photometric = false;         // add the intensity term
    float geometric_weight = 10.0f;       // geometric rows (metres) weigh this much against the
                                          // photometric rows (intensity in [0, 1])
    float error_threshold = 5e-4f;        // tau_ICP on the Co-Fusion error
    int min_inliers = 50;                 // fewer: the fit fails whatever its error (ours)
    float min_inlier_ratio = 0.5f;        // inliers / frame points that found a model pixel (ours)
    // inliers / the model's drawn pixels (both on the finest level's stride grid) below this
    // fail the fit (ours): a model held on a surface that is not its own (an occluder) finds
    // inliers on a part of its pixels only, while the inlier ratio counts only the frame points
    // that found a model pixel. 0 = no test. 0.3-0.45 measured alike (docs/preimage.md).
    float min_model_coverage = 0.4f;
    float min_confidence = 0;  // model surfels below are not used
    // Directions of the 6x6 system (translation of the inliers' centroid, rotation about it,
    // both in metres over the object) weaker than this times its strongest are not stepped
    // along; they move to the weak prior instead (ours, see ConstrainedStep). 0 = plain LDLT on
    // all six. Measured in docs/preimage.md, "Degenerate ICP directions", "The weak
    // directions' prior" and "The model's coverage": 0.001 keeps a face seen head-on from
    // sliding along itself (the learning mask gains on the books and boxes); a fit that cannot
    // slide also passes on an occluder, which min_model_coverage fails.
    double degenerate_eigenvalue_ratio = 0.001;
    // true: the prior those weak directions move to is the prediction with the model's visible
    // centre weighted by image area (each surfel r^2 cos(theta) |p| / z^3), so a face turned
    // edge-on, with all its surfels and few pixels, does not pull it (ours). false: they take
    // no step, staying where the fit is (at the prediction ICP starts from, whose visible
    // centre counts every surfel alike, unless the weak directions turn between iterations).
    bool degenerate_prior_pixel_weighted = true;
    int max_splat_px = 2;           // see RenderOptions
    int fine_stride_px = 2;         // every k-th pixel (and row) at the finest level
    float convergence_m = 1e-5f;    // a level stops when a step moves less than this
    float convergence_rad = 1e-5f;  // ... and turns less than this
    float min_inliers_kept = 0.5f;  // a step keeping fewer than this share of the inliers
                                    // is undone and ends the level (ours)
};

struct IcpResult {
    Eigen::Isometry3f camera_from_object = Eigen::Isometry3f::Identity();
    // Co-Fusion's error sqrt(sum r_i^2) / N_inliers (metres) at the last iteration of the finest
    // level; it shrinks as the target covers more pixels, hence also the RMS below.
    double icp_error = 0;
    double rms_m = 0;  // sqrt(sum r_i^2 / N_inliers), same residuals
    int inliers = 0;
    float inlier_ratio = 0;  // inliers / associated frame points
    // inliers / the model's pixels drawn at the predicted pose inside the frame's crop (the
    // depth layer's box and the model's, grown: Preimage::Track), on the same sampling grid as
    // the frame's points (the finest level, every fine_stride_px-th pixel and row). Usually in
    // [0, 1]; above 1 can happen, since several frame points may find one model pixel (a
    // prediction too far away draws the model small). 0 when the last pass was not the finest
    // level's (a diverged solve, which fails anyway).
    float model_coverage = 0;
    bool passed = false;  // icp_error < threshold, enough inliers (and model_coverage), a
                          // finite solve
    // Where the alignment ended, passed or not (camera_from_object is the prediction when it
    // failed).
    Eigen::Isometry3f aligned = Eigen::Isometry3f::Identity();
};

// Aligns model (its surfels in object coordinates) to frame starting at predicted
// (camera_from_object). The model's own pose is not read. With the degenerate-direction rule
// on, the weak directions move towards weak_prior (a pose) instead of keeping predicted.
IcpResult AlignProjectiveIcp(const FramePyramid& frame, const SurfelModel& model,
                             const Eigen::Isometry3f& predicted, const IcpOptions& options,
                             const Eigen::Isometry3f* weak_prior = nullptr);

// Judges an alignment found by another method exactly as AlignProjectiveIcp judges its own: inc
// maps the frame's camera to the predicted one (the new pose is inc^-1 * predicted); one
// projective association pass at the finest level gives the error, the RMS, the inliers and the
// pass test. finite: the method's own solve stayed finite.
IcpResult ScoreAlignment(const FramePyramid& frame, const SurfelModel& model,
                         const Eigen::Isometry3f& predicted, const Eigen::Isometry3f& inc,
                         bool finite, const IcpOptions& options);

}  // namespace rgbdbench::preimage
