#include "DepthPreprocessing.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "PclBackends.h"

namespace rgbdbench::preimage {

namespace {

// 2x2 block mean of the valid depths that lie within max_jump_m of the block's top-left depth
// (as KinectFusion's pyramid: averaging across a depth edge would invent surfaces).
cv::Mat_<float> HalveDepth(const cv::Mat_<float>& d, float max_jump_m) {
    cv::Mat_<float> out(d.rows / 2, d.cols / 2, 0.0f);
    for (int y = 0; y < out.rows; ++y) {
        const float* r0 = d[2 * y];
        const float* r1 = d[2 * y + 1];
        float* o = out[y];
        for (int x = 0; x < out.cols; ++x) {
            const float c = r0[2 * x];
            if (c <= 0) continue;
            const float v[4] = {c, r0[2 * x + 1], r1[2 * x], r1[2 * x + 1]};
            float sum = 0;
            int n = 0;
            for (float z : v)
                if (z > 0 && std::abs(z - c) < max_jump_m) sum += z, ++n;
            o[x] = sum / n;
        }
    }
    return out;
}

}  // namespace

void ComputeVerticesAndNormals(const cv::Mat_<float>& depth_m, const PinholeCamera& cam,
                               float max_jump_m, cv::Mat_<cv::Vec3f>& vertices,
                               cv::Mat_<cv::Vec3f>& normals) {
    vertices.create(depth_m.size());
    normals.create(depth_m.size());
    for (int y = 0; y < depth_m.rows; ++y) {
        const float* d = depth_m[y];
        cv::Vec3f* v = vertices[y];
        for (int x = 0; x < depth_m.cols; ++x) {
            const float z = d[x];
            v[x] = z > 0 ? cv::Vec3f((x - cam.cx) * z / cam.fx, (y - cam.cy) * z / cam.fy, z)
                         : cv::Vec3f(0, 0, 0);
        }
    }
    normals.setTo(cv::Vec3f(0, 0, 0));
    for (int y = 1; y + 1 < depth_m.rows; ++y) {
        for (int x = 1; x + 1 < depth_m.cols; ++x) {
            const float z = depth_m(y, x);
            if (z <= 0) continue;
            const float zl = depth_m(y, x - 1), zr = depth_m(y, x + 1);
            const float zu = depth_m(y - 1, x), zd = depth_m(y + 1, x);
            if (zl <= 0 || zr <= 0 || zu <= 0 || zd <= 0) continue;
            if (std::abs(zl - z) > max_jump_m || std::abs(zr - z) > max_jump_m ||
                std::abs(zu - z) > max_jump_m || std::abs(zd - z) > max_jump_m)
                continue;
            const cv::Vec3f dx = vertices(y, x + 1) - vertices(y, x - 1);
            const cv::Vec3f dy = vertices(y + 1, x) - vertices(y - 1, x);
            cv::Vec3f n = dx.cross(dy);
            const float len = static_cast<float>(cv::norm(n));
            if (!(len > 0)) continue;
            n /= len;
            if (n.dot(vertices(y, x)) > 0) n = -n;  // towards the camera
            normals(y, x) = n;
        }
    }
}

FramePyramid PreprocessDepth(const cv::Mat& depth_mm, const cv::Mat& rgb, const cv::Mat& mask,
                             const PinholeCamera& camera, cv::Rect roi,
                             const DepthPreprocessingOptions& o) {
    if (depth_mm.type() != CV_16UC1 || rgb.type() != CV_8UC3 || rgb.size() != depth_mm.size())
        throw std::invalid_argument("PreprocessDepth: need CV_16UC1 depth and CV_8UC3 colour of "
                                    "the same size");
    if (!mask.empty() && (mask.type() != CV_8UC1 || mask.size() != depth_mm.size()))
        throw std::invalid_argument("PreprocessDepth: the mask must be CV_8UC1 of image size");
    if (o.pyramid_levels < 1) throw std::invalid_argument("PreprocessDepth: no pyramid level");
    const int unit = 1 << (o.pyramid_levels - 1);
    roi &= cv::Rect(0, 0, depth_mm.cols, depth_mm.rows);
    roi.width -= roi.width % unit;
    roi.height -= roi.height % unit;
    FramePyramid out;
    out.roi = roi;
    if (roi.width < unit * 3 || roi.height < unit * 3) return out;  // nothing to work on

    cv::Mat_<float> depth;
    depth_mm(roi).convertTo(depth, CV_32F, 0.001);
    depth.setTo(0.0f, depth < o.min_depth_m);
    if (o.bilateral_radius_px > 0) {
        // Missing pixels (0 m) are farther than many sigma_depth from any measurement, so they
        // get no weight; they are re-zeroed afterwards. Filtering before masking keeps the
        // support two-sided where the mask cuts through a surface (a one-sided average of a
        // slope would bend the surface, and its normals, along the mask's border).
        cv::Mat_<float> filtered;
        cv::bilateralFilter(depth, filtered, 2 * o.bilateral_radius_px + 1,
                            o.bilateral_sigma_depth_m, o.bilateral_sigma_space_px);
        filtered.setTo(0.0f, depth == 0);
        depth = filtered;
    }
    if (!mask.empty()) depth.setTo(0.0f, mask(roi) == 0);
    out.color = rgb(roi).clone();
    cv::Mat gray;
    cv::cvtColor(out.color, gray, cv::COLOR_RGB2GRAY);
    cv::Mat_<float> intensity;
    gray.convertTo(intensity, CV_32F, 1.0 / 255.0);

    PinholeCamera cam = camera.Cropped(roi.x, roi.y);
    for (int level = 0; level < o.pyramid_levels; ++level) {
        FrameLevel l;
        l.camera = cam;
        ComputeVerticesAndNormals(depth, cam, o.max_depth_jump_m * (1 << level), l.vertices,
                                  l.normals);
        if (o.normal_backend == NormalBackend::kPclIntegralImage)
            ComputeNormalsPcl(
                l.vertices,
                std::max(2.5f, o.pcl_normal_smoothing_px / static_cast<float>(1 << level)),
                o.pcl_max_depth_change_factor, l.normals);
        l.intensity = intensity;
        out.levels.push_back(std::move(l));
        if (level + 1 == o.pyramid_levels) break;
        depth = HalveDepth(depth, o.max_depth_jump_m * (1 << level));
        cv::Mat_<float> half;
        cv::resize(intensity, half, depth.size(), 0, 0, cv::INTER_AREA);
        intensity = half;
        cam = cam.Halved();
    }
    return out;
}

}  // namespace rgbdbench::preimage
