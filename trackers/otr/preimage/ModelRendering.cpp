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
    cv::Mat_<float> zbuf(size, 0.0f);
    const Eigen::Matrix3f R = pose.linear();
    const Eigen::Vector3f t = pose.translation();
    // The z-buffer pass writes only index and depth (splats overdraw a lot); the surfels that
    // won are transformed again below, once per pixel.
    for (size_t i = 0; i < model.surfels.size(); ++i) {
        const Surfel& s = model.surfels[i];
        if (s.confidence < o.min_confidence) continue;
        const Eigen::Vector3f p = R * s.position + t;
        if (p.z() <= 0) continue;
        if ((R * s.normal).dot(p) >= 0) continue;  // seen from behind
        const float u = cam.fx * p.x() / p.z() + cam.cx;
        const float v = cam.fy * p.y() / p.z() + cam.cy;
        const int cu = NearestPixel(u), cv_ = NearestPixel(v);
        const int r = std::clamp(static_cast<int>(s.radius_m * cam.fx / p.z()), 0, o.max_splat_px);
        if (cu + r < 0 || cv_ + r < 0 || cu - r >= size.width || cv_ - r >= size.height) continue;
        const int index = static_cast<int>(i);
        for (int y = std::max(0, cv_ - r); y <= std::min(size.height - 1, cv_ + r); ++y) {
            int* idx = view.index[y];
            float* z = zbuf[y];
            for (int x = std::max(0, cu - r); x <= std::min(size.width - 1, cu + r); ++x) {
                if (idx[x] >= 0 && z[x] <= p.z()) continue;  // the nearest surfel wins
                idx[x] = index;
                z[x] = p.z();
            }
        }
    }
    for (int y = 0; y < size.height; ++y) {
        const int* idx = view.index[y];
        for (int x = 0; x < size.width; ++x) {
            if (idx[x] < 0) continue;
            const Surfel& s = model.surfels[static_cast<size_t>(idx[x])];
            const Eigen::Vector3f p = R * s.position + t;
            const Eigen::Vector3f n = R * s.normal;
            view.vertices(y, x) = cv::Vec3f(p.x(), p.y(), p.z());
            view.normals(y, x) = cv::Vec3f(n.x(), n.y(), n.z());
            view.intensity(y, x) = Gray(s.color);
        }
    }
    return view;
}

ModelView HalveView(const ModelView& view) {
    const cv::Size size(view.index.cols / 2, view.index.rows / 2);
    ModelView out;
    out.index = cv::Mat_<int>(size, -1);
    out.vertices = cv::Mat_<cv::Vec3f>(size, cv::Vec3f(0, 0, 0));
    out.normals = cv::Mat_<cv::Vec3f>(size, cv::Vec3f(0, 0, 0));
    out.intensity = cv::Mat_<float>(size, 0.0f);
    for (int y = 0; y < size.height; ++y)
        for (int x = 0; x < size.width; ++x) {
            int bx = -1, by = -1;
            float best = 0;
            for (int dy = 0; dy < 2; ++dy)
                for (int dx = 0; dx < 2; ++dx) {
                    const int xx = 2 * x + dx, yy = 2 * y + dy;
                    if (view.index(yy, xx) < 0) continue;
                    const float z = view.vertices(yy, xx)[2];
                    if (bx < 0 || z < best) bx = xx, by = yy, best = z;
                }
            if (bx < 0) continue;
            out.index(y, x) = view.index(by, bx);
            out.vertices(y, x) = view.vertices(by, bx);
            out.normals(y, x) = view.normals(by, bx);
            out.intensity(y, x) = view.intensity(by, bx);
        }
    return out;
}

}  // namespace rgbdbench::preimage
