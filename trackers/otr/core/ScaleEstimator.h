// DSST scale estimation (Danelljan et al., BMVC 2014) as CSR-DCF uses it: a 1D correlation
// filter over a pyramid of the (unpadded) target patch at n scales, fHOG features per scale.
#pragma once

#include <opencv2/core.hpp>
#include <vector>

namespace rgbdbench::otr {

struct ScaleOptions {
    int scales = 33;
    float step = 1.02f;
    float sigma_factor = 0.25f;  // label sigma = scales / sqrt(33) * sigma_factor (sqrt(33)/4)
    float model_max_area_px = 512.0f;
    float learning_rate = 0.025f;
    float lambda = 0.01f;
    int cell_px = 4;
    // The authors' DSST (tracker_init.m 97-101, utils/get_scale_subwindow.m): every scale
    // sample resized to a square of the padded template's side, shrunk to model_max_area_px,
    // and all 31 fHOG channels; false: the target's own aspect and the 18 sensitive channels
    // (ours, CSR-DCF's C++ scale features).
    bool square_model = false;
    bool all_hog_channels = false;
    // After OpenCV's CSRT (tracker_csrt_utils.cpp, computeHOG32D with a padding of one cell):
    // its fHOG leaves the outer ring of cells zero but for a truncation channel of 1, rows
    // that are the same at every scale. True: the ring is left out (when the model has at
    // least 3 x 3 cells; an approximation of those constant rows); false: every cell.
    bool interior_cells = false;
    // OpenCV's CSRT resizes every scale sample bilinearly; false: by area averaging where it
    // shrinks by more than 2 (ours, as every patch here).
    bool linear_resampling = false;
};

class ScaleEstimator {
public:
    explicit ScaleEstimator(ScaleOptions options = {});

    // Learns the model from image (CV_8UC3) around centre for a target of base_size_px at
    // relative scale `scale`. Sets up the model size from base_size_px (with square_model from
    // template_side_px, the padded template's side in image pixels; 0: the box's sqrt(area)).
    void Init(const cv::Mat& image, cv::Point2f centre, cv::Size2f base_size_px, float scale,
              float template_side_px = 0);
    // The scale factor (relative to `scale`) that best explains image at centre: one of
    // step^k, k = -(n-1)/2 .. (n-1)/2.
    // samples, when given, receives the scale samples it computed: an Update at the same
    // image, centre and scale (the estimate kept the scale) can reuse them.
    float Estimate(const cv::Mat& image, cv::Point2f centre, float scale,
                   cv::Mat* samples = nullptr) const;
    // Blends a model learnt at (centre, scale) into the current one; samples from an
    // Estimate at exactly this image, centre and scale save computing them again.
    void Update(const cv::Mat& image, cv::Point2f centre, float scale,
                const cv::Mat* samples = nullptr);

    const std::vector<float>& Factors() const { return factors_; }
    // The size every scale sample is resized to (after Init).
    cv::Size ModelSize() const { return model_size_; }
    // The model's numerator (dims x scales, CV_32FC2), for tests.
    const cv::Mat& Numerator() const { return num_; }

private:
    // Rows = feature dimensions, cols = scales, CV_32F, Hann-windowed over scales.
    cv::Mat Samples(const cv::Mat& image, cv::Point2f centre, float scale) const;
    void Learn(const cv::Mat& samples, cv::Mat& num, cv::Mat& den) const;

    ScaleOptions options_;
    std::vector<float> factors_;
    std::vector<float> window_;
    cv::Mat label_fft_;  // 1 x scales, CV_32FC2
    cv::Size2f base_size_px_;
    cv::Size model_size_;
    cv::Mat num_;  // dims x scales CV_32FC2
    cv::Mat den_;  // 1 x scales CV_32F
};

}  // namespace rgbdbench::otr
