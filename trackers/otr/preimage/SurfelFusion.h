// Fusing one aligned frame into the surfel model (ElasticFusion-style, target only): every
// measured target pixel either merges into the model surfel it sees (confidence-weighted
// average) or becomes a new, not yet stable surfel; surfels that stay unconfirmed are cleaned.
#pragma once

#include "DepthPreprocessing.h"
#include "SurfelModel.h"

namespace rgbdbench::preimage {

struct FusionOptions {
    int search_radius_px = 1;            // model surfels projecting this close to the pixel
    float max_depth_delta_m = 0.05f;     // |dz| of a match
    float max_normal_angle_deg = 30.0f;  // normals of a match agree this well
    float confidence_sigma = 0.6f;       // weight exp(-g^2 / 2 s^2), g = normalised radius
                                         // of the pixel from the principal point
    float min_abs_normal_z = 0.2f;       // radius sqrt(2) z / f / max(|n_z|, this)
    int growth_radius_px = 12;           // new surfels only this close to the model's view
    float stable_confidence = 3.0f;      // surfels at least this confident are "stable"
    int clean_after_frames = 20;         // unstable surfels not updated for this long go
    int max_splat_px = 2;                // see RenderOptions
    // The pyramid level fused: 0 = full resolution (Co-Fusion's). Coarser levels give a quarter
    // of the surfels per level, but on the rendered turning box the model then barely grows
    // over newly seen faces (not understood yet), so 0 is the default.
    int level = 0;
    // A pixel whose depth matches a surfel around it but whose normal does not (noisy normals,
    // mostly) adds no surfel there (ours: otherwise each such pixel starts a near-duplicate).
    bool skip_occupied = true;
};

struct FusionStats {
    int merged = 0, added = 0, removed = 0;
    int occupied = 0;  // pixels neither merged nor added: a disagreeing surfel is there
};

// Fuses the frame's level options.level (its pixels are already the target's, see
// PreprocessDepth's mask) into model at model.camera_from_object, then cleans. full_camera is
// the uncropped camera (for the radial weight); frame_index stamps updated surfels.
FusionStats FuseFrame(const FramePyramid& frame, const PinholeCamera& full_camera,
                      cv::Size image_size, int frame_index, const FusionOptions& options,
                      SurfelModel& model);

// A new surfel from a camera-frame measurement (vertex, unit normal facing the camera).
Surfel MakeSurfel(const Eigen::Isometry3f& camera_from_object, const Eigen::Vector3f& vertex,
                  const Eigen::Vector3f& normal, const Eigen::Vector3f& color, float focal_px,
                  float weight, int frame_index, float min_abs_normal_z);

// Adds every pixel of the frame's level as a surfel of the given confidence (initialisation
// from the first frame's mask).
void AddAllPixels(const FramePyramid& frame, int level, float confidence, int frame_index,
                  float min_abs_normal_z, SurfelModel& model);

}  // namespace rgbdbench::preimage
