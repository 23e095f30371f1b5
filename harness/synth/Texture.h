// Procedural textures (CV_8UC3, R,G,B order), so that no image asset is needed: everything is a
// pure function of its arguments and the random generator's state.
#pragma once

#include <opencv2/core.hpp>
#include <random>

namespace rgbdbench::synth {

using Rng = std::mt19937;

cv::Mat MakeCheckerTexture(int size_px, int cells, const cv::Vec3b& a, const cv::Vec3b& b);

// Stripes of period_px, alternately a and b, at angle_deg from vertical.
cv::Mat MakeStripeTexture(int size_px, int period_px, double angle_deg, const cv::Vec3b& a,
                          const cv::Vec3b& b);

// Smooth value noise around base: features about feature_px wide, amplitude in grey levels.
cv::Mat MakeNoiseTexture(int size_px, int feature_px, const cv::Vec3b& base, double amplitude,
                         Rng& rng);

// Wood-like planks: horizontal grain with per-plank tone changes.
cv::Mat MakeWoodTexture(int size_px, int planks, const cv::Vec3b& base, Rng& rng);

// A printed cover: background colour, a title block, a picture of a few shapes, lines of
// "text" (small dark blocks) and a border. width_px x height_px.
cv::Mat MakeBookCoverTexture(int width_px, int height_px, const cv::Vec3b& background, Rng& rng);

// Page edges: fine light lines along u.
cv::Mat MakePageEdgeTexture(int width_px, int height_px, Rng& rng);

// Spine: background with a vertical title strip.
cv::Mat MakeSpineTexture(int width_px, int height_px, const cv::Vec3b& background, Rng& rng);

// A packaging print (cereal-box like): coloured bands, a big logo disc, text blocks.
cv::Mat MakeCartonTexture(int width_px, int height_px, const cv::Vec3b& background, Rng& rng);

}  // namespace rgbdbench::synth
