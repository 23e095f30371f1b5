#include "OccluderCue.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "Patch.h"       // BoxPixels
#include "Redetector.h"  // MedianDepthMm

namespace rgbdbench::otr {

OccluderCue::OccluderCue(OccluderOptions options) : options_(options) {
    if (!(options_.margin_mm >= 0) || !(options_.margin_growth_mm >= 0) ||
        !(options_.reference_fraction > 0 && options_.reference_fraction <= 1))
        throw std::invalid_argument(
            "OccluderCue: negative margin, or reference fraction not in (0, 1]");
}

std::optional<float> OccluderCue::CentreDepthMm(const cv::Mat& depth, const cv::Rect2f& box) const {
    const float f = options_.reference_fraction;
    const cv::Rect2f centre(box.x + box.width * (1 - f) / 2, box.y + box.height * (1 - f) / 2,
                            box.width * f, box.height * f);
    return MedianDepthMm(depth, centre, options_.min_depth_mm);
}

void OccluderCue::Reset(const cv::Mat& depth, const cv::Rect2f& box) {
    reference_mm_ = followed_mm_ = CentreDepthMm(depth, box);
    stale_frames_ = unfollowed_frames_ = 0;
}

float OccluderCue::MarginMm() const {
    return options_.margin_mm + options_.margin_growth_mm * static_cast<float>(stale_frames_);
}

std::optional<float> OccluderCue::PlaceDepthMm(const cv::Mat& depth, const cv::Rect2f& box,
                                               const cv::Mat& mask) const {
    std::optional<float> d;
    if (!mask.empty()) d = MedianDepthMm(depth, box, options_.min_depth_mm, mask);
    if (!d) d = CentreDepthMm(depth, box);
    return d;
}

bool OccluderCue::Behind(const cv::Mat& depth, const cv::Rect2f& box, const cv::Mat& mask) const {
    if (!reference_mm_) return false;
    const std::optional<float> d = PlaceDepthMm(depth, box, mask);
    return d && *d > *reference_mm_ + MarginMm();
}

bool OccluderCue::AtReferenceDepth(const cv::Mat& depth, const cv::Rect2f& box,
                                   const cv::Mat& mask) const {
    if (!reference_mm_) return false;
    const std::optional<float> d = PlaceDepthMm(depth, box, mask);
    return d && std::abs(*d - *reference_mm_) <= options_.margin_mm;
}

float OccluderCue::ReachMm(float tolerance_mm, float growth_mm) const {
    return tolerance_mm + growth_mm * static_cast<float>(unfollowed_frames_);
}

bool OccluderCue::WithinReach(const cv::Mat& depth, const cv::Rect2f& box, const cv::Mat& mask,
                              float tolerance_mm, float growth_mm) const {
    if (!followed_mm_) return true;
    const std::optional<float> d = PlaceDepthMm(depth, box, mask);
    return !d || std::abs(*d - *followed_mm_) <= ReachMm(tolerance_mm, growth_mm);
}

void OccluderCue::Follow(const cv::Mat& depth, const cv::Rect2f& box, const cv::Mat& mask,
                         bool tracked, float tolerance_mm, float growth_mm) {
    if (tracked && followed_mm_) {
        const std::optional<float> d = PlaceDepthMm(depth, box, mask);
        if (d && std::abs(*d - *followed_mm_) <= ReachMm(tolerance_mm, growth_mm)) {
            followed_mm_ = d;
            unfollowed_frames_ = 0;
            return;
        }
    }
    ++unfollowed_frames_;
}

float OccluderCue::Measure(const cv::Mat& depth, const cv::Rect2f& box) const {
    if (depth.empty() || !reference_mm_) return 0.0f;
    CV_Assert(depth.type() == CV_16UC1);
    const cv::Rect r = BoxPixels(box, depth.size());
    if (r.area() <= 0) return 0.0f;
    const float limit = *reference_mm_ - MarginMm();
    int nearer = 0;
    for (int y = r.y; y < r.br().y; ++y) {
        const uint16_t* d = depth.ptr<uint16_t>(y);
        for (int x = r.x; x < r.br().x; ++x)
            nearer += d[x] > 0 && d[x] >= options_.min_depth_mm && d[x] < limit;
    }
    const double area = std::max(1.0, static_cast<double>(r.area()));
    return std::min(1.0f, static_cast<float>(nearer / area));
}

void OccluderCue::Advance(const cv::Mat& depth, const cv::Rect2f& box, bool refresh,
                          const cv::Mat& mask) {
    if (refresh) {
        if (const std::optional<float> d = PlaceDepthMm(depth, box, mask)) {
            reference_mm_ = followed_mm_ = d;
            stale_frames_ = unfollowed_frames_ = 0;
            return;
        }
    }
    if (reference_mm_) ++stale_frames_;
}

}  // namespace rgbdbench::otr
