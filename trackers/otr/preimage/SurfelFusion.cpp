#include "SurfelFusion.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "ModelRendering.h"

namespace rgbdbench::preimage {

namespace {

Eigen::Vector3f ToEigen(const cv::Vec3f& v) { return {v[0], v[1], v[2]}; }
// The colour of pixel (x, y) of pyramid level `level` (its top-left full-resolution pixel).
Eigen::Vector3f ColorAt(const cv::Mat& rgb, int x, int y, int level) {
    const cv::Vec3b c = rgb.at<cv::Vec3b>(y << level, x << level);
    return {static_cast<float>(c[0]), static_cast<float>(c[1]), static_cast<float>(c[2])};
}

}  // namespace

Surfel MakeSurfel(const Eigen::Isometry3f& pose, const Eigen::Vector3f& vertex,
                  const Eigen::Vector3f& normal, const Eigen::Vector3f& color, float focal_px,
                  float weight, int frame_index, float min_abs_normal_z) {
    Surfel s;
    const Eigen::Isometry3f object_from_camera = pose.inverse();
    s.position = object_from_camera * vertex;
    s.normal = object_from_camera.linear() * normal;  // rotation only
    s.color = color;
    // The disc that covers the pixel's footprint on a surface tilted by acos(|n_z|).
    s.radius_m =
        std::sqrt(2.0f) * vertex.z() / focal_px / std::max(std::abs(normal.z()), min_abs_normal_z);
    s.confidence = weight;
    s.last_update_frame = frame_index;
    return s;
}

void AddAllPixels(const FramePyramid& frame, int level, float confidence, int frame_index,
                  float min_abs_normal_z, SurfelModel& model) {
    if (frame.levels.empty()) return;
    level = std::min(level, static_cast<int>(frame.levels.size()) - 1);
    const FrameLevel& f = frame.levels[static_cast<size_t>(level)];
    for (int y = 0; y < f.vertices.rows; ++y)
        for (int x = 0; x < f.vertices.cols; ++x) {
            const Eigen::Vector3f n = ToEigen(f.normals(y, x));
            if (n.isZero()) continue;
            model.surfels.push_back(MakeSurfel(model.camera_from_object, ToEigen(f.vertices(y, x)),
                                               n, ColorAt(frame.color, x, y, level), f.camera.fx,
                                               confidence, frame_index, min_abs_normal_z));
        }
}

FusionStats FuseFrame(const FramePyramid& frame, const PinholeCamera& full, cv::Size image_size,
                      int frame_index, const FusionOptions& o, SurfelModel& model) {
    FusionStats stats;
    if (frame.levels.empty()) return stats;
    const int level = std::min(o.level, static_cast<int>(frame.levels.size()) - 1);
    const FrameLevel& f = frame.levels[static_cast<size_t>(level)];
    const int growth_px = o.growth_radius_px >> level;
    const Eigen::Isometry3f& pose = model.camera_from_object;
    const ModelView view =
        RenderModel(model, pose, f.camera, f.vertices.size(), RenderOptions{0.0f, o.max_splat_px});
    // Where new surfels may appear: near what the model already covers (the segmentation may
    // leak into the background; the model grows only from its own border).
    cv::Mat near = view.index >= 0;
    if (growth_px > 0)  // a square (separable, fast) of the growth radius
        cv::dilate(near, near,
                   cv::getStructuringElement(cv::MORPH_RECT,
                                             cv::Size(2 * growth_px + 1, 2 * growth_px + 1)));
    const float cos_max = std::cos(o.max_normal_angle_deg * static_cast<float>(M_PI) / 180.0f);
    const float half_diag = 0.5f * std::hypot(static_cast<float>(image_size.width),
                                              static_cast<float>(image_size.height));
    const float inv_2s2 = 1.0f / (2 * o.confidence_sigma * o.confidence_sigma);
    const size_t old_count = model.surfels.size();
    std::vector<Surfel> added;
    for (int y = 0; y < f.vertices.rows; ++y) {
        for (int x = 0; x < f.vertices.cols; ++x) {
            const Eigen::Vector3f n = ToEigen(f.normals(y, x));
            if (n.isZero()) continue;
            const Eigen::Vector3f p = ToEigen(f.vertices(y, x));
            // The best match: the nearest in depth among compatible surfels around the pixel.
            // A surfel at the pixel's depth whose normal disagrees (a noisy normal, more often
            // than not) still occupies the surface there: no new surfel on top of it.
            int best = -1;
            float best_dz = o.max_depth_delta_m;
            bool occupied = false;
            for (int dy = -o.search_radius_px; dy <= o.search_radius_px; ++dy)
                for (int dx = -o.search_radius_px; dx <= o.search_radius_px; ++dx) {
                    const int xx = x + dx, yy = y + dy;
                    if (xx < 0 || yy < 0 || xx >= view.index.cols || yy >= view.index.rows)
                        continue;
                    const int i = view.index(yy, xx);
                    if (i < 0) continue;
                    const float dz = std::abs(view.vertices(yy, xx)[2] - p.z());
                    if (dz >= o.max_depth_delta_m) continue;
                    occupied = true;
                    if (dz >= best_dz || ToEigen(view.normals(yy, xx)).dot(n) < cos_max) continue;
                    best = i;
                    best_dz = dz;
                }
            const float gx = static_cast<float>((x << level) + frame.roi.x) - full.cx;
            const float gy = static_cast<float>((y << level) + frame.roi.y) - full.cy;
            const float g2 = (gx * gx + gy * gy) / (half_diag * half_diag);
            const float w = std::exp(-g2 * inv_2s2);
            const Eigen::Vector3f color = ColorAt(frame.color, x, y, level);
            if (best >= 0) {
                Surfel& s = model.surfels[static_cast<size_t>(best)];
                if (s.last_update_frame == frame_index) continue;  // one merge per frame
                const Surfel m =
                    MakeSurfel(pose, p, n, color, f.camera.fx, w, frame_index, o.min_abs_normal_z);
                const float c = s.confidence, sum = c + w;
                s.position = (c * s.position + w * m.position) / sum;
                s.normal = (c * s.normal + w * m.normal).normalized();
                s.color = (c * s.color + w * m.color) / sum;
                s.radius_m = (c * s.radius_m + w * m.radius_m) / sum;
                s.confidence = sum;
                s.last_update_frame = frame_index;
                ++stats.merged;
            } else if (occupied && o.skip_occupied) {
                ++stats.occupied;
            } else if (near.at<uint8_t>(y, x) != 0) {
                added.push_back(
                    MakeSurfel(pose, p, n, color, f.camera.fx, w, frame_index, o.min_abs_normal_z));
            }
        }
    }
    stats.added = static_cast<int>(added.size());
    // Clean: unstable surfels (not the ones just added) that no frame confirmed for a while.
    const size_t before = model.surfels.size();
    model.surfels.erase(std::remove_if(model.surfels.begin(), model.surfels.begin() + old_count,
                                       [&](const Surfel& s) {
                                           return s.confidence < o.stable_confidence &&
                                                  frame_index - s.last_update_frame >
                                                      o.clean_after_frames;
                                       }),
                        model.surfels.begin() + old_count);
    stats.removed = static_cast<int>(before - model.surfels.size());
    model.surfels.insert(model.surfels.end(), added.begin(), added.end());
    return stats;
}

}  // namespace rgbdbench::preimage
