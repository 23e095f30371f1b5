#include "Preimage.h"

#include "PclBackends.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <vector>

namespace rgbdbench::preimage {

namespace {

// Median of the measured depths under mask, metres; 0 when none.
float MedianMaskedDepth(const cv::Mat& depth_mm, const cv::Mat& mask, float min_depth_m) {
    std::vector<uint16_t> values;
    const cv::Rect box = cv::boundingRect(mask);
    const auto min_mm = static_cast<uint16_t>(std::min(65535.0f, min_depth_m * 1000.0f));
    for (int y = box.y; y < box.br().y; ++y) {
        const uint16_t* d = depth_mm.ptr<uint16_t>(y);
        const uint8_t* m = mask.ptr<uint8_t>(y);
        for (int x = box.x; x < box.br().x; ++x)
            if (m[x] != 0 && d[x] >= min_mm && d[x] > 0) values.push_back(d[x]);
    }
    if (values.empty()) return 0;
    auto mid = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
    std::nth_element(values.begin(), mid, values.end());
    return *mid * 0.001f;
}

// Box of the camera-facing surfels projected at pose (empty when none lands in the image).
cv::Rect ProjectedBox(const SurfelModel& model, const Eigen::Isometry3f& pose,
                      const PinholeCamera& cam, cv::Size size) {
    float x0 = std::numeric_limits<float>::max(), y0 = x0, x1 = -x0, y1 = -x0;
    for (const Surfel& s : model.surfels) {
        const Eigen::Vector3f p = pose * s.position;
        if (p.z() <= 0 || (pose.linear() * s.normal).dot(p) >= 0) continue;
        const Eigen::Vector2f uv = cam.Project(p);
        x0 = std::min(x0, uv.x()), x1 = std::max(x1, uv.x());
        y0 = std::min(y0, uv.y()), y1 = std::max(y1, uv.y());
    }
    if (x1 < x0) return {};
    const cv::Rect image(0, 0, size.width, size.height);
    x0 = std::clamp(x0, -1.0f, static_cast<float>(size.width));
    x1 = std::clamp(x1, -1.0f, static_cast<float>(size.width));
    y0 = std::clamp(y0, -1.0f, static_cast<float>(size.height));
    y1 = std::clamp(y1, -1.0f, static_cast<float>(size.height));
    return cv::Rect(cv::Point(static_cast<int>(std::floor(x0)), static_cast<int>(std::floor(y0))),
                    cv::Point(static_cast<int>(std::ceil(x1)) + 1,
                              static_cast<int>(std::ceil(y1)) + 1)) &
           image;
}

// The pixels of mask whose depth lies within spread_m of median_m: the target's depth layer (a
// segmentation that leaks onto the background must not put the wall into the model).
cv::Mat DepthLayer(const cv::Mat& depth_mm, const cv::Mat& mask, float median_m, float spread_m) {
    cv::Mat layer = cv::Mat::zeros(mask.size(), CV_8U);
    const cv::Rect box = cv::boundingRect(mask);
    const float lo = (median_m - spread_m) * 1000.0f, hi = (median_m + spread_m) * 1000.0f;
    for (int y = box.y; y < box.br().y; ++y) {
        const uint16_t* d = depth_mm.ptr<uint16_t>(y);
        const uint8_t* m = mask.ptr<uint8_t>(y);
        uint8_t* o = layer.ptr<uint8_t>(y);
        for (int x = box.x; x < box.br().x; ++x)
            if (m[x] != 0 && d[x] > 0 && d[x] >= lo && d[x] <= hi) o[x] = 255;
    }
    return layer;
}

// Milliseconds since t, and t moved to now.
double Lap(std::chrono::steady_clock::time_point& t) {
    const auto now = std::chrono::steady_clock::now();
    const double ms = std::chrono::duration<double, std::milli>(now - t).count();
    t = now;
    return ms;
}

// The mask and depth loops read depth and mask together: both must be what they claim.
void CheckInputs(const cv::Mat& depth_mm, const cv::Mat& mask) {
    if (depth_mm.type() != CV_16UC1)
        throw std::invalid_argument("Preimage: depth must be CV_16UC1 (mm)");
    if (!mask.empty() && (mask.type() != CV_8UC1 || mask.size() != depth_mm.size()))
        throw std::invalid_argument("Preimage: mask must be CV_8UC1 of the depth image's size");
}

cv::Rect Grown(const cv::Rect& r, int margin) {
    return cv::Rect(r.x - margin, r.y - margin, r.width + 2 * margin, r.height + 2 * margin);
}

}  // namespace

IcpResult AlignModel(const FramePyramid& frame, const SurfelModel& model,
                     const Eigen::Isometry3f& predicted, const IcpOptions& options,
                     const Eigen::Isometry3f* weak_prior) {
    return options.backend == IcpBackend::kProjective
               ? AlignProjectiveIcp(frame, model, predicted, options, weak_prior)
               : AlignWithPcl(frame, model, predicted, options);
}

float PlainMedian(std::vector<std::pair<float, double>>& values) {
    if (values.empty()) return 0;
    const auto mid = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
    std::nth_element(values.begin(), mid, values.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    return mid->first;
}

float WeightedMedian(std::vector<std::pair<float, double>>& values) {
    if (values.empty()) return 0;
    const auto by_value = [](const auto& a, const auto& b) { return a.first < b.first; };
    double need = 0;
    for (const auto& v : values) need += v.second;
    need *= 0.5;
    // Quickselect: halve the range towards the element where the weight reaches half.
    auto first = values.begin(), last = values.end();
    while (last - first > 1) {
        const auto mid = first + (last - first) / 2;
        std::nth_element(first, mid, last, by_value);
        double left = 0;
        for (auto it = first; it != mid; ++it) left += it->second;
        if (left >= need) {
            last = mid;
        } else {
            need -= left;
            first = mid;
        }
    }
    return first->first;
}

Preimage::Preimage(PreimageOptions options) : options_(std::move(options)) {}

ProjectionOptions Preimage::ProjectionNow() const {
    ProjectionOptions o = options_.projection;
    o.min_confidence = projection_threshold_;
    return o;
}

bool Preimage::Init(const cv::Mat& rgb, const cv::Mat& depth_mm, const PinholeCamera& camera,
                    const cv::Mat& mask, int frame_index) {
    initialised_ = false;
    failures_ = 0;
    model_ = SurfelModel{};
    projection_threshold_ = options_.projection.adaptive_confidence
                                ? options_.projection.adaptive_initial_confidence
                                : options_.projection.min_confidence;
    if (depth_mm.empty() || mask.empty()) return false;
    CheckInputs(depth_mm, mask);
    if (cv::countNonZero(mask) == 0) return false;
    const float z = MedianMaskedDepth(depth_mm, mask, options_.depth.min_depth_m);
    if (!(z > 0)) return false;
    const cv::Mat layer = DepthLayer(depth_mm, mask, z, options_.max_depth_from_median_m);
    const cv::Rect roi = Grown(cv::boundingRect(layer), options_.crop_margin_px);
    const FramePyramid frame = PreprocessDepth(depth_mm, rgb, layer, camera, roi, options_.depth);
    if (frame.levels.empty()) return false;
    // Object coordinates: the camera's axes, origin at the centroid of the first view.
    const FrameLevel& f = frame.levels[0];
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    int n = 0;
    for (int y = 0; y < f.vertices.rows; ++y)
        for (int x = 0; x < f.vertices.cols; ++x)
            if (f.normals(y, x) != cv::Vec3f(0, 0, 0)) {
                const cv::Vec3f& v = f.vertices(y, x);
                sum += Eigen::Vector3d(v[0], v[1], v[2]);
                ++n;
            }
    if (n < options_.icp.min_inliers) return false;
    model_.camera_from_object = Eigen::Isometry3f::Identity();
    model_.camera_from_object.translation() = (sum / n).cast<float>();
    // The first mask is the given target: its surfels start stable.
    AddAllPixels(frame, options_.fusion.level, options_.fusion.stable_confidence, frame_index,
                 options_.fusion.min_abs_normal_z, model_);
    const ProjectedMask projection =
        ProjectModel(model_, model_.camera_from_object, camera, depth_mm.size(), ProjectionNow());
    aspect_ = projection.aspect;
    initialised_ = true;
    return true;
}

Eigen::Isometry3f Preimage::PredictPose(const cv::Mat& depth_mm, const PinholeCamera& camera,
                                        const cv::Mat& mask, cv::Point2f centre) const {
    if (depth_mm.empty() || mask.empty()) return PredictPoseAt(camera, 0.0f, centre);
    CheckInputs(depth_mm, mask);
    return PredictPoseAt(camera, MedianMaskedDepth(depth_mm, mask, options_.depth.min_depth_m),
                         centre);
}

Eigen::Isometry3f Preimage::PredictPoseAt(const PinholeCamera& camera, float z, cv::Point2f centre,
                                          bool pixel_weighted) const {
    Eigen::Isometry3f pose = model_.camera_from_object;
    if (!(z > 0)) return pose;
    // The visible surfels at the previous pose: their centre, and how far behind their median
    // depth that centre lies (the measured median depth is of the visible surface too). Each
    // counts 1, or (when pixel_weighted) its image area, f^2 pi r^2 cos(theta) |p| / z^3 for a
    // disc of radius r at p whose normal is at theta from the ray: r^2 facing / z^3.
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    double weight_sum = 0;
    std::vector<std::pair<float, double>> depths;  // depth, weight (1 unless pixel_weighted)
    for (const Surfel& s : model_.surfels) {
        const Eigen::Vector3f p = pose * s.position;
        const float facing = -(pose.linear() * s.normal).dot(p);
        if (p.z() > 0 && facing > 0) {
            const double w = pixel_weighted
                                 ? static_cast<double>(s.radius_m) * s.radius_m * facing /
                                       (static_cast<double>(p.z()) * p.z() * p.z())
                                 : 1.0;
            sum += w * s.position.cast<double>();
            weight_sum += w;
            depths.emplace_back(p.z(), w);
        }
    }
    if (depths.empty() || !(weight_sum > 0)) return pose;
    const Eigen::Vector3f visible_centre = (sum / weight_sum).cast<float>();
    const float median = pixel_weighted ? WeightedMedian(depths) : PlainMedian(depths);
    const float behind = (pose * visible_centre).z() - median;
    pose.translation() =
        camera.BackProject(centre.x, centre.y, z + behind) - pose.linear() * visible_centre;
    return pose;
}

void Preimage::Prune(const cv::Mat& depth_mm, const cv::Mat& target, const cv::Rect& support,
                     const PinholeCamera& camera, PruningStats& stats) {
    const PruningOptions& o = options_.pruning;
    stats.contradicted = RemoveContradicted(depth_mm, target, support, camera, o, model_);
    stats.over_budget = EnforceBudget(o.max_surfels, options_.fusion.stable_confidence, model_);
}

PreimageStep Preimage::Track(const cv::Mat& rgb, const cv::Mat& depth_mm,
                             const PinholeCamera& camera, const cv::Mat& mask, cv::Point2f centre,
                             int frame_index) {
    PreimageStep step;
    step.surfel_count = model_.surfels.size();
    if (!initialised_ || depth_mm.empty()) return step;
    CheckInputs(depth_mm, mask);
    auto t = std::chrono::steady_clock::now();
    const float z = MedianMaskedDepth(depth_mm, mask, options_.depth.min_depth_m);
    const Eigen::Isometry3f predicted = PredictPoseAt(camera, z, centre);
    const cv::Rect box = ProjectedBox(model_, predicted, camera, depth_mm.size());
    const int margin = std::max(options_.crop_margin_px, options_.fusion.growth_radius_px);
    const cv::Mat layer = z > 0 ? DepthLayer(depth_mm, mask, z, options_.max_depth_from_median_m)
                                : cv::Mat::zeros(depth_mm.size(), CV_8U);
    // Only where there is target data (plus the filter's support) and the model could be.
    const cv::Rect roi =
        Grown(box, margin) & Grown(cv::boundingRect(layer), options_.depth.bilateral_radius_px + 1);
    step.ms.prediction = Lap(t);
    const FramePyramid frame = PreprocessDepth(depth_mm, rgb, layer, camera, roi, options_.depth);
    step.ms.preprocessing = Lap(t);
    const bool weighted_prior = options_.icp.backend == IcpBackend::kProjective &&
                                options_.icp.degenerate_eigenvalue_ratio > 0 &&
                                options_.icp.degenerate_prior_pixel_weighted;
    const Eigen::Isometry3f prior =
        weighted_prior ? PredictPoseAt(camera, z, centre, true) : predicted;
    step.icp =
        AlignModel(frame, model_, predicted, options_.icp, weighted_prior ? &prior : nullptr);
    step.ms.icp = Lap(t);
    step.fitted = step.icp.passed;
    model_.camera_from_object =  // the prediction when it failed, unless keep_failed_icp_pose
        !step.icp.passed && options_.keep_failed_icp_pose && step.icp.aligned.matrix().allFinite()
            ? step.icp.aligned
            : step.icp.camera_from_object;
    if (step.fitted) {
        step.fusion =
            FuseFrame(frame, camera, depth_mm.size(), frame_index, options_.fusion, model_);
        Prune(depth_mm, layer, cv::boundingRect(mask), camera, step.pruning);
    }
    step.ms.fusion = Lap(t);
    step.projection = ProjectModel(model_, model_.camera_from_object, camera, depth_mm.size(),
                                   ProjectionNow(), depth_mm);
    if (options_.projection.adaptive_confidence && step.fitted)
        projection_threshold_ =
            NextConfidenceThreshold(projection_threshold_, step.projection,
                                    static_cast<double>(depth_mm.total()), options_.projection);
    step.segmentation_agreement = SegmentationAgreement(step.projection.mask, mask);
    step.mask_usable = step.fitted && step.projection.area_px > options_.min_mask_area_px &&
                       step.projection.depth_agreement >= options_.min_depth_agreement &&
                       step.segmentation_agreement >= options_.min_segmentation_agreement;
    if (step.mask_usable) aspect_ = step.projection.aspect;
    step.ms.projection = Lap(t);
    failures_ = step.fitted ? 0 : failures_ + 1;
    // Only after enough failures: the outgrown test counts the layer's pixels.
    const auto outgrown_or_lost = [&] {
        return step.segmentation_agreement < options_.restart_below_segmentation_agreement ||
               cv::countNonZero(layer) > options_.restart_min_pixels_per_surfel *
                                             static_cast<double>(model_.surfels.size());
    };
    if (options_.restart_after_failures > 0 && failures_ >= options_.restart_after_failures &&
        outgrown_or_lost()) {
        SurfelModel old = std::move(model_);  // Init starts a new one
        const float aspect = aspect_;
        step.restarted = Init(rgb, depth_mm, camera, layer, frame_index);
        if (!step.restarted) {  // keep the old model rather than none
            model_ = std::move(old);
            aspect_ = aspect;
            initialised_ = true;
        }
    }
    step.surfel_count = model_.surfels.size();
    return step;
}

}  // namespace rgbdbench::preimage
