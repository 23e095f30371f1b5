// Small synthetic inputs for the otr tests: textures, and RGB-D sequences of a moving square.
#pragma once

#include <rgbdbench/plugin_abi.h>
#include <opencv2/core.hpp>

namespace rgbdbench::otr::testing {

// Smooth random colour texture (CV_8UC3), reproducible from seed; blur_px sets the grain.
cv::Mat Texture(cv::Size size, int seed, double blur_px = 2.0);
// Smooth random CV_32F map with zero mean.
cv::Mat RandomMap(cv::Size size, int seed, double blur_px = 1.5);

// An RGB-D frame over mats that must outlive it (rgb CV_8UC3 R,G,B; depth CV_16UC1 or empty).
RgbdbenchFrame MakeFrame(const cv::Mat& rgb, const cv::Mat& depth, int index);

// A scene: textured background at background_mm, a textured square target of side side_px
// at target_mm with its top-left at (x, y); visible=false draws only the background.
struct Scene {
    cv::Mat rgb, depth;
};
Scene RenderSquare(cv::Size size, double x, double y, int side_px, bool visible,
                   double target_mm = 1200, double background_mm = 3000);
// Paints the target's pattern (red and green checks over a texture made from texture_seed)
// as a square of side side_px with its top-left at (x, y) and at depth_mm over the scene.
// Another seed makes a twin of the same colours with its own print.
void PaintSquare(Scene& scene, double x, double y, int side_px, double depth_mm,
                 int texture_seed = 5);

}  // namespace rgbdbench::otr::testing
