#include "Patch.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace rgbdbench::otr {

cv::Rect PatchRect(cv::Point2f centre, cv::Size2f region) {
    const int w = std::max(1, static_cast<int>(std::lround(region.width)));
    const int h = std::max(1, static_cast<int>(std::lround(region.height)));
    const int x0 = static_cast<int>(std::floor(centre.x - w / 2.0f + 0.5f));
    const int y0 = static_cast<int>(std::floor(centre.y - h / 2.0f + 0.5f));
    return cv::Rect(x0, y0, w, h);
}

cv::Rect BoxPixels(const cv::Rect2f& box, cv::Size image) {
    return cv::Rect(
               cv::Point(static_cast<int>(std::floor(box.x)), static_cast<int>(std::floor(box.y))),
               cv::Point(static_cast<int>(std::ceil(box.br().x)),
                         static_cast<int>(std::ceil(box.br().y)))) &
           cv::Rect(0, 0, image.width, image.height);
}

cv::Mat PatchMaskToImage(const cv::Mat& patch_mask, cv::Point2f centre, cv::Size2f region,
                         cv::Size image) {
    cv::Mat out = cv::Mat::zeros(image, CV_8U);
    const cv::Rect wanted = PatchRect(centre, region);
    const cv::Rect inside = wanted & cv::Rect(0, 0, image.width, image.height);
    if (inside.area() == 0) return out;
    cv::Mat full;
    cv::resize(patch_mask, full, wanted.size(), 0, 0, cv::INTER_NEAREST);
    full(inside - wanted.tl()).copyTo(out(inside));
    return out;
}

cv::Mat ExtractPatch(const cv::Mat& image, cv::Point2f centre, cv::Size2f region, cv::Size out_size,
                     PatchBorder border) {
    if (image.empty() || out_size.width < 1 || out_size.height < 1)
        throw std::invalid_argument("ExtractPatch: empty image or output size");
    const cv::Rect wanted = PatchRect(centre, region);
    const int x0 = wanted.x, y0 = wanted.y, w = wanted.width, h = wanted.height;
    const cv::Rect inside = wanted & cv::Rect(0, 0, image.cols, image.rows);
    cv::Mat cut;
    const int interp = border == PatchBorder::kZero ? cv::INTER_NEAREST : cv::INTER_LINEAR;
    if (inside.area() == 0) {
        cut = cv::Mat(h, w, image.type(), cv::Scalar::all(0));
        if (border == PatchBorder::kReplicate) {
            // Entirely outside: the nearest image pixel everywhere.
            const int cx = std::clamp(x0 + w / 2, 0, image.cols - 1);
            const int cy = std::clamp(y0 + h / 2, 0, image.rows - 1);
            cut = cv::Mat(h, w, image.type());
            cv::Mat px = image(cv::Rect(cx, cy, 1, 1));
            cv::repeat(px, h, w, cut);
        }
    } else if (inside == wanted) {
        cut = image(wanted);
    } else {
        cv::copyMakeBorder(
            image(inside), cut, inside.y - y0, y0 + h - inside.br().y, inside.x - x0,
            x0 + w - inside.br().x,
            border == PatchBorder::kZero ? cv::BORDER_CONSTANT : cv::BORDER_REPLICATE,
            cv::Scalar::all(0));
    }
    if (cut.size() == out_size) return cut.clone();
    cv::Mat out;
    cv::resize(
        cut, out, out_size, 0, 0,
        (interp == cv::INTER_LINEAR && cut.cols > out_size.width * 2) ? cv::INTER_AREA : interp);
    return out;
}

}  // namespace rgbdbench::otr
