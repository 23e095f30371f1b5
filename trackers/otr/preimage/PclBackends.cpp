#include "PclBackends.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <pcl/features/integral_image_normal.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/registration/gicp.h>
#include <pcl/registration/icp.h>

#include "ModelRendering.h"

namespace rgbdbench::preimage {

namespace {

pcl::PointNormal PointOf(const cv::Vec3f& v, const cv::Vec3f& n) {
    pcl::PointNormal p;
    p.x = v[0], p.y = v[1], p.z = v[2];
    p.normal_x = n[0], p.normal_y = n[1], p.normal_z = n[2];
    p.curvature = 0;
    return p;
}

// Every k-th of the pixels where (vertices, normals) hold a point, k so that at most max_points.
pcl::PointCloud<pcl::PointNormal>::Ptr Subsampled(const cv::Mat_<cv::Vec3f>& vertices,
                                                  const cv::Mat_<cv::Vec3f>& normals,
                                                  const cv::Mat_<int>* drawn, int max_points) {
    std::vector<cv::Point> valid;
    for (int y = 0; y < vertices.rows; ++y)
        for (int x = 0; x < vertices.cols; ++x) {
            if (drawn != nullptr ? (*drawn)(y, x) < 0 : normals(y, x) == cv::Vec3f(0, 0, 0))
                continue;
            valid.emplace_back(x, y);
        }
    auto cloud = std::make_shared<pcl::PointCloud<pcl::PointNormal>>();
    const size_t step =
        std::max<size_t>(1, (valid.size() + max_points - 1) / std::max(1, max_points));
    for (size_t i = 0; i < valid.size(); i += step)
        cloud->push_back(PointOf(vertices(valid[i]), normals(valid[i])));
    return cloud;
}

pcl::PointCloud<pcl::PointXYZ>::Ptr Positions(const pcl::PointCloud<pcl::PointNormal>& c) {
    auto out = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
    out->reserve(c.size());
    for (const auto& p : c) out->push_back(pcl::PointXYZ(p.x, p.y, p.z));
    return out;
}

template <typename Registration, typename Cloud>
bool Register(Registration& r, const Cloud& source, const Cloud& target, const IcpOptions& o,
              Eigen::Matrix4f& transform) {
    r.setMaxCorrespondenceDistance(o.max_distance_m);
    r.setMaximumIterations(o.pcl_max_iterations);
    r.setTransformationEpsilon(static_cast<double>(o.convergence_m) * o.convergence_m);
    r.setInputSource(source);
    r.setInputTarget(target);
    typename Cloud::element_type aligned;
    r.align(aligned);
    transform = r.getFinalTransformation();
    return r.hasConverged();
}

}  // namespace

IcpResult AlignWithPcl(const FramePyramid& frame, const SurfelModel& model,
                       const Eigen::Isometry3f& predicted, const IcpOptions& o) {
    if (frame.levels.empty() || model.Empty())
        return ScoreAlignment(frame, model, predicted, Eigen::Isometry3f::Identity(), false, o);
    const FrameLevel& f = frame.levels[0];
    // The frame's points, and the model's surface visible at the prediction (camera frame).
    const auto source = Subsampled(f.vertices, f.normals, nullptr, o.pcl_max_points);
    const ModelView view = RenderModel(model, predicted, f.camera, f.vertices.size(),
                                       RenderOptions{o.min_confidence, o.max_splat_px});
    const auto target = Subsampled(view.vertices, view.normals, &view.index, o.pcl_max_points);
    const size_t needed = static_cast<size_t>(std::max(6, o.min_inliers));
    if (source->size() < needed || target->size() < needed)
        return ScoreAlignment(frame, model, predicted, Eigen::Isometry3f::Identity(), false, o);
    Eigen::Matrix4f transform = Eigen::Matrix4f::Identity();
    bool converged = false;
    if (o.backend == IcpBackend::kPclGicp) {
        pcl::GeneralizedIterativeClosestPoint<pcl::PointXYZ, pcl::PointXYZ> gicp;
        converged = Register(gicp, Positions(*source), Positions(*target), o, transform);
    } else {
        pcl::IterativeClosestPointWithNormals<pcl::PointNormal, pcl::PointNormal> icp;
        converged = Register(icp, source, target, o, transform);
    }
    Eigen::Isometry3f inc = Eigen::Isometry3f::Identity();
    inc.linear() = transform.topLeftCorner<3, 3>();
    inc.translation() = transform.topRightCorner<3, 1>();
    return ScoreAlignment(frame, model, predicted, inc, converged && transform.allFinite(), o);
}

void ComputeNormalsPcl(const cv::Mat_<cv::Vec3f>& vertices, float smoothing_px,
                       float max_depth_change_factor, cv::Mat_<cv::Vec3f>& normals) {
    normals.create(vertices.size());
    normals.setTo(cv::Vec3f(0, 0, 0));
    if (vertices.cols < 3 || vertices.rows < 3) return;
    auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>(
        static_cast<uint32_t>(vertices.cols), static_cast<uint32_t>(vertices.rows));
    const float nan = std::numeric_limits<float>::quiet_NaN();
    for (int y = 0; y < vertices.rows; ++y)
        for (int x = 0; x < vertices.cols; ++x) {
            const cv::Vec3f& v = vertices(y, x);
            (*cloud)(static_cast<size_t>(x), static_cast<size_t>(y)) =
                v[2] > 0 ? pcl::PointXYZ(v[0], v[1], v[2]) : pcl::PointXYZ(nan, nan, nan);
        }
    cloud->is_dense = false;
    pcl::IntegralImageNormalEstimation<pcl::PointXYZ, pcl::Normal> estimation;
    estimation.setNormalEstimationMethod(estimation.AVERAGE_3D_GRADIENT);
    estimation.setMaxDepthChangeFactor(max_depth_change_factor);
    estimation.setNormalSmoothingSize(smoothing_px);
    estimation.setInputCloud(cloud);
    pcl::PointCloud<pcl::Normal> out;
    estimation.compute(out);
    for (int y = 0; y < vertices.rows; ++y)
        for (int x = 0; x < vertices.cols; ++x) {
            const pcl::Normal& p = out(static_cast<size_t>(x), static_cast<size_t>(y));
            cv::Vec3f n(p.normal_x, p.normal_y, p.normal_z);
            const float len = static_cast<float>(cv::norm(n));
            if (vertices(y, x)[2] <= 0 || !std::isfinite(len) || !(len > 0)) continue;
            n /= len;
            if (n.dot(vertices(y, x)) > 0) n = -n;  // towards the camera
            normals(y, x) = n;
        }
}

}  // namespace rgbdbench::preimage
