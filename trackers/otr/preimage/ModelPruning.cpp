#include "ModelPruning.h"

#include <algorithm>
#include <cmath>

namespace rgbdbench::preimage {

int RemoveContradicted(const cv::Mat& depth_mm, const cv::Mat& target, const cv::Rect& support,
                       const PinholeCamera& cam, const PruningOptions& o, SurfelModel& model) {
    if (o.remove_after_misses <= 0 || depth_mm.empty() || target.empty()) return 0;
    const cv::Rect area = support & cv::Rect(0, 0, depth_mm.cols, depth_mm.rows);
    if (area.empty()) return 0;
    const Eigen::Matrix3f R = model.camera_from_object.linear();
    const Eigen::Vector3f t = model.camera_from_object.translation();
    const float tol = o.miss_depth_tolerance_m;
    for (Surfel& s : model.surfels) {
        const Eigen::Vector3f p = R * s.position + t;
        if (p.z() <= 0 || (R * s.normal).dot(p) >= 0) continue;  // behind, or seen from behind
        const int u = NearestPixel(cam.fx * p.x() / p.z() + cam.cx);
        const int v = NearestPixel(cam.fy * p.y() / p.z() + cam.cy);
        if (!area.contains(cv::Point(u, v))) continue;
        const uint16_t d_mm = depth_mm.at<uint16_t>(v, u);
        if (d_mm == 0) continue;  // no measurement: no evidence
        const float d = d_mm * 0.001f;
        if (d < p.z() - tol) continue;  // something is in front of it: no evidence
        const bool confirmed = target.at<uint8_t>(v, u) != 0 && d <= p.z() + tol;
        s.misses = confirmed ? 0 : s.misses + 1;
    }
    const size_t before = model.surfels.size();
    model.surfels.erase(
        std::remove_if(model.surfels.begin(), model.surfels.end(),
                       [&](const Surfel& s) { return s.misses >= o.remove_after_misses; }),
        model.surfels.end());
    return static_cast<int>(before - model.surfels.size());
}

int EnforceBudget(int max_surfels, float stable_confidence, SurfelModel& model) {
    std::vector<Surfel>& s = model.surfels;
    if (max_surfels <= 0 || s.size() <= static_cast<size_t>(max_surfels)) return 0;
    const auto better = [&](const Surfel& a, const Surfel& b) {
        const bool sa = a.confidence >= stable_confidence, sb = b.confidence >= stable_confidence;
        if (sa != sb) return sa;
        if (a.last_update_frame != b.last_update_frame)
            return a.last_update_frame > b.last_update_frame;
        return a.confidence > b.confidence;
    };
    const size_t removed = s.size() - static_cast<size_t>(max_surfels);
    std::nth_element(s.begin(), s.begin() + max_surfels, s.end(), better);
    s.resize(static_cast<size_t>(max_surfels));
    return static_cast<int>(removed);
}

}  // namespace rgbdbench::preimage
