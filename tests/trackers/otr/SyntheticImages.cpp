#include "SyntheticImages.h"

#include <opencv2/imgproc.hpp>

namespace rgbdbench::otr::testing {

cv::Mat Texture(cv::Size size, int seed, double blur_px) {
    cv::RNG rng(static_cast<uint64_t>(seed) * 7919 + 1);
    cv::Mat noise(size, CV_8UC3);
    rng.fill(noise, cv::RNG::UNIFORM, cv::Scalar::all(0), cv::Scalar::all(256));
    cv::Mat out;
    cv::GaussianBlur(noise, out, cv::Size(0, 0), blur_px);
    cv::normalize(out, out, 0, 255, cv::NORM_MINMAX);
    return out;
}

cv::Mat RandomMap(cv::Size size, int seed, double blur_px) {
    cv::RNG rng(static_cast<uint64_t>(seed) * 104729 + 3);
    cv::Mat noise(size, CV_32F);
    rng.fill(noise, cv::RNG::NORMAL, 0.0, 1.0);
    cv::Mat out;
    cv::GaussianBlur(noise, out, cv::Size(0, 0), blur_px);
    out -= cv::mean(out)[0];
    return out;
}

RgbdbenchFrame MakeFrame(const cv::Mat& rgb, const cv::Mat& depth, int index) {
    RgbdbenchFrame f{};
    f.width = rgb.cols;
    f.height = rgb.rows;
    f.rgb = rgb.data;
    f.rgb_stride_bytes = static_cast<int32_t>(rgb.step);
    if (!depth.empty()) {
        f.depth = reinterpret_cast<const uint16_t*>(depth.data);
        f.depth_stride_bytes = static_cast<int32_t>(depth.step);
    }
    f.intrinsics = {525.0, 525.0, rgb.cols / 2.0, rgb.rows / 2.0};
    f.frame_index = index;
    return f;
}

void PaintSquare(Scene& s, double x, double y, int side_px, double depth_mm, int texture_seed) {
    const cv::Mat target = [texture_seed] {
        cv::Mat t = Texture(cv::Size(128, 128), texture_seed, 3.0);
        cv::Mat checks(t.size(), CV_8UC3);
        for (int yy = 0; yy < t.rows; ++yy)
            for (int xx = 0; xx < t.cols; ++xx)
                checks.at<cv::Vec3b>(yy, xx) =
                    ((xx / 16 + yy / 16) % 2) ? cv::Vec3b(230, 40, 40) : cv::Vec3b(40, 200, 60);
        cv::addWeighted(t, 0.3, checks, 0.7, 0, t);
        return t;
    }();
    cv::Mat tile;
    cv::resize(target, tile, cv::Size(side_px, side_px), 0, 0, cv::INTER_AREA);
    // Sub-pixel placement by an affine warp of the tile.
    cv::Mat m = (cv::Mat_<double>(2, 3) << 1, 0, x, 0, 1, y);
    cv::Mat mask(tile.size(), CV_8U, cv::Scalar(255)), wmask;
    cv::warpAffine(tile, s.rgb, m, s.rgb.size(), cv::INTER_LINEAR, cv::BORDER_TRANSPARENT);
    cv::warpAffine(mask, wmask, m, s.rgb.size(), cv::INTER_NEAREST);
    s.depth.setTo(cv::Scalar(depth_mm), wmask);
}

Scene RenderSquare(cv::Size size, double x, double y, int side_px, bool visible, double target_mm,
                   double background_mm) {
    Scene s;
    // Background: large-grain texture. Target: a bold colour pattern.
    s.rgb = Texture(size, 11, 6.0);
    s.rgb = s.rgb * 0.6;
    s.depth = cv::Mat(size, CV_16UC1, cv::Scalar(background_mm));
    if (visible) PaintSquare(s, x, y, side_px, target_mm);
    return s;
}

}  // namespace rgbdbench::otr::testing
