#include "ModelProjection.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "MaskBoxFit.h"

namespace rgbdbench::preimage {

ProjectedMask ProjectModel(const SurfelModel& model, const Eigen::Isometry3f& pose,
                           const PinholeCamera& cam, cv::Size size, const ProjectionOptions& o,
                           const cv::Mat& depth_mm) {
    ProjectedMask out;
    out.mask = cv::Mat::zeros(size, CV_8U);
    const Eigen::Matrix3f R = pose.linear();
    const Eigen::Vector3f t = pose.translation();
    const bool test_depth = o.depth_tolerance_m > 0 && !depth_mm.empty() &&
                            depth_mm.type() == CV_16UC1 && depth_mm.size() == size;
    const float tol_mm = o.depth_tolerance_m * 1000.0f;
    // Mark surfel centres; the dilation closes the gaps between them.
    std::vector<cv::Point> points;
    points.reserve(model.surfels.size());
    double confidence_sum = 0;
    for (const Surfel& s : model.surfels) {
        if (s.confidence < o.min_confidence) continue;
        const Eigen::Vector3f p = R * s.position + t;
        if (p.z() <= 0 || (R * s.normal).dot(p) >= 0) continue;
        const int u = NearestPixel(cam.fx * p.x() / p.z() + cam.cx);
        const int v = NearestPixel(cam.fy * p.y() / p.z() + cam.cy);
        if (u < 0 || v < 0 || u >= size.width || v >= size.height) continue;
        if (test_depth) {
            const uint16_t d = depth_mm.at<uint16_t>(v, u);
            if (d > 0) {
                if (std::abs(static_cast<float>(d) - p.z() * 1000.0f) > tol_mm) {
                    ++out.contradicted;
                    continue;
                }
                ++out.agreeing;
            }
        }
        out.mask.at<uint8_t>(v, u) = 255;
        points.emplace_back(u, v);
        confidence_sum += s.confidence;
    }
    out.drawn = static_cast<int>(points.size());
    if (out.drawn > 0) out.mean_confidence = static_cast<float>(confidence_sum / out.drawn);
    if (out.agreeing + out.contradicted > 0)
        out.depth_agreement =
            static_cast<float>(out.agreeing) / static_cast<float>(out.agreeing + out.contradicted);
    if (points.empty()) return out;
    // Morphology and components on the points' box only (plus the dilation margin).
    const int margin = o.dilation_px;
    const cv::Rect roi =
        (cv::boundingRect(points) + cv::Size(2 * margin, 2 * margin) - cv::Point(margin, margin)) &
        cv::Rect(0, 0, size.width, size.height);
    cv::Mat part = out.mask(roi);
    if (o.dilation_px > 1) {
        const cv::Mat element =
            cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(o.dilation_px, o.dilation_px));
        cv::dilate(part, part, element);
        if (o.closing) cv::erode(part, part, element);
    }
    cv::Mat labels, stats, centroids;
    const int n = cv::connectedComponentsWithStats(part, labels, stats, centroids, 8, CV_32S);
    int best = 0, best_area = 0;
    for (int i = 1; i < n; ++i)
        if (stats.at<int>(i, cv::CC_STAT_AREA) > best_area)
            best = i, best_area = stats.at<int>(i, cv::CC_STAT_AREA);
    if (best == 0) return out;
    part.setTo(0);
    part.setTo(255, labels == best);
    out.area_px = best_area;
    out.box = cv::Rect(
        stats.at<int>(best, cv::CC_STAT_LEFT) + roi.x, stats.at<int>(best, cv::CC_STAT_TOP) + roi.y,
        stats.at<int>(best, cv::CC_STAT_WIDTH), stats.at<int>(best, cv::CC_STAT_HEIGHT));
    const cv::Rect fit = o.ratio_aspect_fit ? RatioFitBox(part) : out.box;
    out.aspect = static_cast<float>(fit.width) / static_cast<float>(fit.height);
    return out;
}

float NextConfidenceThreshold(float threshold, const ProjectedMask& projection,
                              double image_area_px, const ProjectionOptions& o) {
    const double average =
        image_area_px > 0 ? projection.area_px / image_area_px * projection.mean_confidence : 0.0;
    return std::min(std::max(threshold, static_cast<float>(average)), o.adaptive_max_confidence);
}

float SegmentationAgreement(const cv::Mat& projection, const cv::Mat& segmentation) {
    if (projection.empty() || segmentation.empty() || projection.size() != segmentation.size())
        return 0;
    const cv::Rect support = cv::boundingRect(segmentation);
    if (support.area() == 0) return 0;
    const cv::Mat p = projection(support) != 0, s = segmentation(support) != 0;
    const int both = cv::countNonZero(p & s), either = cv::countNonZero(p | s);
    return either > 0 ? static_cast<float>(both) / static_cast<float>(either) : 0.0f;
}

}  // namespace rgbdbench::preimage
