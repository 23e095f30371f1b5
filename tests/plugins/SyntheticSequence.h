// A synthetic RGB-D sequence with known ground truth: a textured square sliding by a fixed
// shift per frame over a textured background. Frames are laid out as the harness lays them out
// (R,G,B bytes, 16-bit depth in mm) but with padded rows, so that a plugin that ignores
// rgb_stride_bytes or depth_stride_bytes sees a sheared image.
#pragma once

#include <rgbdbench/plugin_abi.h>

#include <opencv2/core.hpp>
#include <vector>

namespace rgbdbench::tests {

struct MovingSquareOptions {
    int width_px = 320;
    int height_px = 240;
    int frame_count = 40;
    int square_px = 48;                  // side of the square
    cv::Point start_px{60, 50};          // top-left of the square in frame 0
    cv::Point shift_px_per_frame{4, 2};  // added to the top-left every frame
    // Frames [hidden_from, hidden_to) show the background only (the target is absent), and the
    // square stops moving while hidden, reappearing where it was last seen.
    int hidden_from = -1;
    int hidden_to = -1;
    int background_depth_mm = 3000;
    int square_depth_mm = 1500;
    unsigned seed = 7;
};

class SyntheticSequence {
public:
    explicit SyntheticSequence(const MovingSquareOptions& options);

    int FrameCount() const { return static_cast<int>(rgb_.size()); }
    // A view of frame i in the ABI's layout; valid while this object lives.
    RgbdbenchFrame Frame(int i) const;
    // The square's box in frame i; nothing when it is hidden.
    bool Visible(int i) const { return visible_[i]; }
    const RgbdbenchBox& Truth(int i) const { return truth_[i]; }
    const MovingSquareOptions& Options() const { return options_; }

private:
    MovingSquareOptions options_;
    std::vector<cv::Mat> rgb_;    // CV_8UC3 R,G,B views into wider buffers (padded rows)
    std::vector<cv::Mat> depth_;  // CV_16UC1 views into wider buffers
    std::vector<RgbdbenchBox> truth_;
    std::vector<bool> visible_;
};

// Intersection over union of two boxes (0 when either is empty).
double IntersectionOverUnion(const RgbdbenchBox& a, const RgbdbenchBox& b);
// Distance between the centres of two boxes, px.
double CentreError(const RgbdbenchBox& a, const RgbdbenchBox& b);

}  // namespace rgbdbench::tests
