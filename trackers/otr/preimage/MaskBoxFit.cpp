#include "MaskBoxFit.h"

#include <array>
#include <limits>
#include <opencv2/imgproc.hpp>

namespace rgbdbench::preimage {

cv::Rect MinMaxBox(const cv::Mat& mask) {
    CV_Assert(mask.empty() || mask.type() == CV_8UC1);
    if (mask.empty()) return cv::Rect();
    return cv::boundingRect(mask);
}

cv::Rect RatioFitBox(const cv::Mat& mask) {
    const cv::Rect outer = MinMaxBox(mask);
    if (outer.area() == 0) return outer;
    // Counts inside the min-max box; every mask pixel is in it, so "outside" is total - inside.
    cv::Mat sums;
    cv::integral(mask(outer) != 0, sums, CV_32S);  // 255 per mask pixel
    const double total = sums.at<int>(outer.height, outer.width) / 255.0;
    auto inside = [&](const cv::Rect& r) {  // r in min-max-box coordinates
        return (sums.at<int>(r.y + r.height, r.x + r.width) - sums.at<int>(r.y, r.x + r.width) -
                sums.at<int>(r.y + r.height, r.x) + sums.at<int>(r.y, r.x)) /
               255.0;
    };
    auto ratio = [&](const cv::Rect& r) {
        const double in = inside(r);
        const double denominator = (r.area() - in) + (total - in);
        return denominator > 0 ? in / denominator : std::numeric_limits<double>::infinity();
    };
    // The authors' four changes [dx dy dw dh]: shrink the left, top, right, bottom side.
    const std::array<cv::Vec4i, 4> changes = {cv::Vec4i{1, 0, -1, 0}, cv::Vec4i{0, 1, 0, -1},
                                              cv::Vec4i{0, 0, -1, 0}, cv::Vec4i{0, 0, 0, -1}};
    cv::Rect box(0, 0, outer.width, outer.height);
    double best = ratio(box);
    for (bool modified = true; modified;) {
        modified = false;
        for (const cv::Vec4i& c : changes) {
            const cv::Rect next(box.x + c[0], box.y + c[1], box.width + c[2], box.height + c[3]);
            if (next.width < 1 || next.height < 1) continue;
            const double r = ratio(next);
            if (r > best) {
                best = r;
                box = next;
                modified = true;
            }
        }
    }
    return box + outer.tl();
}

}  // namespace rgbdbench::preimage
