// Colour + depth segmentation of the target in its patch (CSR-rgbd++, Kart et al., ECCVW 2018,
// on CSR-DCF's segmentation): HSV histograms of foreground (the box, Epanechnikov-weighted) and
// background (the rest of the patch), a depth prior from 1D depth histograms, a location prior
// from the box, and Kristan et al.'s (ACCV 2014) MRF regularisation of the posteriors.
//
// Everything here is in patch coordinates: rgb CV_8UC3 (R,G,B), depth CV_16UC1 in mm of the
// same size (0 = missing) or empty, box the target box inside the patch.
#pragma once

#include <opencv2/core.hpp>
#include <vector>

namespace rgbdbench::otr {

struct SegmentationOptions {
    int color_bins = 8;  // per HSV channel (8^3 = 512 bins)
    float color_learning_rate = 0.04f;
    bool use_depth = true;  // depth prior (when the frame has depth)
    int depth_bins = 101;   // of depth_bin_mm each, from 0 mm
    float depth_bin_mm = 100.0f;
    float depth_min_mm = 100.0f;              // depth below this is missing: never foreground
    float depth_fg_window_sigma_bins = 3.3f;  // Gaussian around the previous foreground peak
    float depth_fg_learning_rate = 0.15f;
    float depth_bg_learning_rate = 0.15f;
    float histogram_regulariser = 1e-4f;  // added to every normalised bin
    float location_prior_min = 0.5f;
    float location_prior_max = 0.9f;
    float area_px = 1000.0f;  // the MRF runs on the patch resized to about this area
    int mrf_max_iterations = 50;
    float mrf_convergence = 0.1f;  // stop when the mean log-likelihood changes less

    // Where the authors' code (ugurkart/OTR, on CSR-DCF's) differs, docs/otr-vs-reference.md
    // section 2 gives the measured choice; the values in brackets are theirs.
    // Class priors of the colour posterior: p_o h_o(c) L_o / (p_o h_o(c) L_o + p_b h_b(c) L_b),
    // L the location and depth priors [p_b = 5/3, p_o = 1 / (1 + p_b) = 0.375]: the authors'
    // values, adopted (every variant gains over three seeds of the rendered suite; 1 and 1
    // were ours).
    float class_prior_object = 0.375f;
    float class_prior_background = 5.0f / 3.0f;
    // Radius of the Epanechnikov kernel of the location prior and of the foreground colour
    // histogram's weights, in half-sizes of the box: 1 reaches the middle of its sides, sqrt 2
    // its corners [1.4142].
    float kernel_radius_half_sizes = 1.0f;
    // The background colour histogram counts the pixels outside the box but within this many
    // box widths (heights) of it on either side [0.5]; 0: every pixel of the patch outside it.
    float background_ring_box_sizes = 0.0f;
    // Foreground colour and depth histograms from the segmentation mask inside the box (colour
    // weighted by the kernel, depth counted) instead of the whole kernel-weighted box [true].
    bool foreground_from_mask = false;
    // Depth regularisers added to the normalised histograms (then normalised again): to the
    // foreground a triangle peaking at its mode, falling by peak / depth_bins per bin [0.02];
    // to the background this much in all, spread evenly [0.2]. The authors add nothing to the
    // colour histograms [histogram_regulariser 0].
    float depth_fg_peak_regulariser = 0.0f;
    float depth_bg_total_regulariser = 0.0f;
    // Ours: the foreground depth histogram moves with the target. Each update measures where
    // the box's foreground depth peaks (the centroid of the mode's bin and its two neighbours)
    // and its change since the last update, averaged half-and-half with the change before;
    // the blended histogram is then shifted by that motion, so the next frame's prior expects
    // the target where its depth is heading. A change of more than depth_fg_max_motion_bins in
    // one update is not the target's motion (an occluder, the background where the target
    // was): the motion starts again from zero at the new peak. So does an update whose
    // foreground has depth on fewer than depth_fg_min_depth_fraction of its pixels (the next
    // measured peak is the new start). false (the authors' rule, ours before): the histogram
    // stays where it was learnt, and a target nearing the camera faster than the learning rate
    // follows leaves it (the
    // brisk suite's box_depth_scale: every variant 0.409 with false, 1.000 with true;
    // docs/results.md, "Off the renderings the defaults were chosen on").
    bool depth_fg_follows_motion = true;
    float depth_fg_max_motion_bins = 3.0f;
    float depth_fg_min_depth_fraction = 0.5f;
    // Ours, off: a depth counts into the two bins whose centres it lies between, weighted by
    // its distance to each (linear binning), and the prior reads the histograms interpolated
    // the same way, so that it changes smoothly with depth. false (the authors'): one bin, and
    // a target 10 mm across a bin edge from where it was learnt, with background in the next
    // bin, reads as background (s10/kettle_revisit). On the twenty-one renderings it fixes
    // kettle_revisit and is noise elsewhere, a loss with faster motion and with exact depth
    // (docs/results.md, "Linear depth bins").
    bool depth_soft_bins = false;
};

struct SegmentationResult {
    cv::Mat mask;              // CV_8U, patch size, 1 = target
    cv::Mat foreground;        // CV_32F, patch size, MRF foreground probability
    float box_area_ratio = 0;  // mask pixels inside the box / box area
};

class ColorDepthSegmenter {
public:
    explicit ColorDepthSegmenter(SegmentationOptions options = {});

    // Builds the histograms from scratch (with foreground_from_mask: from the box, then again
    // from the segmentation of this patch with them).
    void Init(const cv::Mat& rgb, const cv::Mat& depth, const cv::Rect2f& box);
    // The depth histograms only, from scratch at box (the colour ones are kept): the authors'
    // restart after re-detection (rgbd_plugin_process_frame.m 30-51). Before Init: Init.
    void RestartDepth(const cv::Mat& rgb, const cv::Mat& depth, const cv::Rect2f& box);
    // depth_fg_follows_motion: the next update's measured peak starts the motion again from
    // zero. For frames the histograms do not learn from (the target covered, lost, or a cue's
    // freeze): the change over them is not one update's motion.
    void ForgetDepthMotion() {
        fg_peak_bin_ = -1;
        fg_peak_motion_bins_ = 0;
    }
    // Segments the patch with the current histograms.
    SegmentationResult Segment(const cv::Mat& rgb, const cv::Mat& depth,
                               const cv::Rect2f& box) const;
    // Blends histograms extracted at box into the model (learning rates above). mask (CV_8U,
    // patch size, non-zero = target; e.g. this frame's SegmentationResult::mask) is where the
    // foreground histograms come from with foreground_from_mask; empty, or no mask pixel with
    // weight inside the box: the box.
    void Update(const cv::Mat& rgb, const cv::Mat& depth, const cv::Rect2f& box,
                const cv::Mat& mask = cv::Mat());

    // Per-pixel p_d = h_fg / (h_fg + h_bg) of the patch's depth (CV_32F, patch size); 0 where
    // depth is missing. Empty depth or use_depth off: 0.5 everywhere.
    cv::Mat DepthPrior(const cv::Mat& depth) const;
    // Epanechnikov kernel over box, normalised to max 1, clipped to [min, max] (CV_32F).
    cv::Mat LocationPrior(cv::Size size, const cv::Rect2f& box) const;
    // The colour posterior before the MRF (CV_32F, rgb's size) for per-pixel object and
    // background priors prior_o, prior_b (CV_32F, rgb's size): with the class priors p_o, p_b,
    // p_o h_o L_o / (p_o h_o L_o + p_b h_b L_b).
    cv::Mat ColorPosterior(const cv::Mat& rgb, const cv::Mat& prior_o,
                           const cv::Mat& prior_b) const;

    const std::vector<float>& ColorForeground() const { return color_fg_; }
    const std::vector<float>& ColorBackground() const { return color_bg_; }
    const std::vector<float>& DepthForeground() const { return depth_fg_; }
    const std::vector<float>& DepthBackground() const { return depth_bg_; }

private:
    struct Histograms {
        std::vector<float> color_fg, color_bg, depth_fg, depth_bg;
        double fg_depth_valid_fraction = 0;  // of the foreground's pixels, those with depth
    };
    Histograms Extract(const cv::Mat& rgb, const cv::Mat& depth, const cv::Rect2f& box,
                       int depth_peak_bin, const cv::Mat& mask) const;
    float Kernel(float x, float y, const cv::Rect2f& box) const;  // Epanechnikov, max 1
    void ColorPosteriors(const cv::Mat& rgb, const cv::Mat& prior_o, const cv::Mat& prior_b,
                         cv::Mat& prob_o, cv::Mat& prob_b) const;
    cv::Mat ColorBins(const cv::Mat& rgb) const;  // CV_32S bin index per pixel
    // The bins a depth counts into: weight 1 - upper_weight to lower, upper_weight to upper
    // (depth_soft_bins; else one bin, weight 0).
    struct DepthBin {
        int lower = 0, upper = 0;
        float upper_weight = 0;
    };
    DepthBin DepthBinOf(uint16_t depth) const;

    SegmentationOptions options_;
    std::vector<float> color_fg_, color_bg_, depth_fg_, depth_bg_;
    bool has_depth_model_ = false;
    // depth_fg_follows_motion: where the foreground depth last peaked (a bin position; < 0:
    // not measured since the last restart) and that peak's motion per update (bins).
    float fg_peak_bin_ = -1, fg_peak_motion_bins_ = 0;
};

}  // namespace rgbdbench::otr
