#include "ModelRendering.h"

#include <algorithm>
#include <cmath>

namespace rgbdbench::preimage {

ModelView RenderModel(const SurfelModel& model, const Eigen::Isometry3f& pose,
                      const PinholeCamera& cam, cv::Size size, const RenderOptions& o) {
    ModelView view;
    view.index = cv::Mat_<int>(size, -1);
    view.vertices = cv::Mat_<cv::Vec3f>(size, cv::Vec3f(0, 0, 0));
    view.normals = cv::Mat_<cv::Vec3f>(size, cv::Vec3f(0, 0, 0));
    view.intensity = cv::Mat_<float>(size, 0.0f);
    const Eigen::Matrix3f R = pose.linear();
    const Eigen::Vector3f t = pose.translation();
    for (size_t i = 0; i < model.surfels.size(); ++i) {
        const Surfel& s = model.surfels[i];
        if (s.confidence < o.min_confidence) continue;
        const Eigen::Vector3f p = R * s.position + t;
        if (p.z() <= 0) continue;
        const Eigen::Vector3f n = R * s.normal;
        if (n.dot(p) >= 0) continue;  // seen from behind
        const float u = cam.fx * p.x() / p.z() + cam.cx;
        const float v = cam.fy * p.y() / p.z() + cam.cy;
        const int cu = static_cast<int>(std::lround(u)), cv_ = static_cast<int>(std::lround(v));
        const int r = std::clamp(static_cast<int>(s.radius_m * cam.fx / p.z()), 0, o.max_splat_px);
        if (cu + r < 0 || cv_ + r < 0 || cu - r >= size.width || cv_ - r >= size.height) continue;
        for (int y = std::max(0, cv_ - r); y <= std::min(size.height - 1, cv_ + r); ++y) {
            for (int x = std::max(0, cu - r); x <= std::min(size.width - 1, cu + r); ++x) {
                int& idx = view.index(y, x);
                // z-buffer: the nearest surfel wins.
                if (idx >= 0 && view.vertices(y, x)[2] <= p.z()) continue;
                idx = static_cast<int>(i);
                view.vertices(y, x) = cv::Vec3f(p.x(), p.y(), p.z());
                view.normals(y, x) = cv::Vec3f(n.x(), n.y(), n.z());
                view.intensity(y, x) = Gray(s.color);
            }
        }
    }
    return view;
}

}  // namespace rgbdbench::preimage
