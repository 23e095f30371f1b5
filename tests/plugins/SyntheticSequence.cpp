#include "SyntheticSequence.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace rgbdbench::tests {
namespace {

// Colour noise smoothed over blur_px: a texture correlation filters can lock on to.
cv::Mat Texture(cv::RNG& rng, cv::Size size, double blur_px) {
    cv::Mat texture(size, CV_8UC3);
    rng.fill(texture, cv::RNG::UNIFORM, cv::Scalar::all(0), cv::Scalar::all(256));
    cv::GaussianBlur(texture, texture, cv::Size(), blur_px);
    cv::normalize(texture, texture, 0, 255, cv::NORM_MINMAX);
    return texture;
}

constexpr int kPaddingPx = 13;  // extra pixels per row, so strides differ from width * channels

}  // namespace

SyntheticSequence::SyntheticSequence(const MovingSquareOptions& o) : options_(o) {
    cv::RNG rng(o.seed);
    const cv::Mat background = Texture(rng, cv::Size(o.width_px, o.height_px), 3.0);
    cv::Mat square = Texture(rng, cv::Size(o.square_px, o.square_px), 1.5);
    // A tint and a dark border make the square differ from the background in colour and edges.
    square = square * 0.6 + cv::Scalar(90, 20, 20);
    cv::rectangle(square, cv::Rect(0, 0, o.square_px, o.square_px), cv::Scalar(0, 0, 0), 2);

    cv::Point top_left = o.start_px;
    for (int i = 0; i < o.frame_count; ++i) {
        const bool hidden = i >= o.hidden_from && i < o.hidden_to;
        if (i > 0 && !hidden && !(i == o.hidden_to)) top_left += o.shift_px_per_frame;
        const cv::Rect placed(top_left, cv::Size(o.square_px, o.square_px));

        cv::Mat rgb_buffer(o.height_px, o.width_px + kPaddingPx, CV_8UC3, cv::Scalar::all(255));
        cv::Mat rgb = rgb_buffer.colRange(0, o.width_px);
        background.copyTo(rgb);
        cv::Mat depth_buffer(o.height_px, o.width_px + kPaddingPx, CV_16UC1, cv::Scalar(1));
        cv::Mat depth = depth_buffer.colRange(0, o.width_px);
        depth.setTo(o.background_depth_mm);
        if (!hidden) {
            square.copyTo(rgb(placed));
            depth(placed).setTo(o.square_depth_mm);
        }
        rgb_.push_back(rgb);
        depth_.push_back(depth);
        truth_.push_back(
            {double(placed.x), double(placed.y), double(placed.width), double(placed.height)});
        visible_.push_back(!hidden);
    }
}

RgbdbenchFrame SyntheticSequence::Frame(int i) const {
    RgbdbenchFrame f{};
    f.width = rgb_[i].cols;
    f.height = rgb_[i].rows;
    f.rgb = rgb_[i].ptr<uint8_t>();
    f.rgb_stride_bytes = static_cast<int64_t>(rgb_[i].step);
    f.depth = depth_[i].ptr<uint16_t>();
    f.depth_stride_bytes = static_cast<int64_t>(depth_[i].step);
    f.intrinsics = {525.0, 525.0, f.width / 2.0, f.height / 2.0};
    f.frame_index = i;
    return f;
}

double IntersectionOverUnion(const RgbdbenchBox& a, const RgbdbenchBox& b) {
    const double w = std::min(a.x + a.w, b.x + b.w) - std::max(a.x, b.x);
    const double h = std::min(a.y + a.h, b.y + b.h) - std::max(a.y, b.y);
    if (w <= 0 || h <= 0 || a.w <= 0 || a.h <= 0 || b.w <= 0 || b.h <= 0) return 0.0;
    const double inter = w * h;
    return inter / (a.w * a.h + b.w * b.h - inter);
}

double CentreError(const RgbdbenchBox& a, const RgbdbenchBox& b) {
    return std::hypot((a.x + a.w / 2) - (b.x + b.w / 2), (a.y + a.h / 2) - (b.y + b.h / 2));
}

}  // namespace rgbdbench::tests
