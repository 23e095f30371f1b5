#include "CsrtTracker.h"

namespace rgbdbench::trackers {
namespace {

using Params = cv::TrackerCSRT::Params;

// Checks what OpenCV would otherwise turn into an assertion, a crash or a silent no-op.
Params Validated(const ParameterTable<Params>& table, const Params& p) {
    const auto& require = [&](bool ok, const char* key, const char* what) {
        table.Require(ok, key, what);
    };
    require(p.use_hog || p.use_color_names || p.use_gray || p.use_rgb, "use_hog",
            "true when use_color_names, use_gray and use_rgb are all false (no features left)");
    require(
        p.window_function == "hann" || p.window_function == "cheb" || p.window_function == "kaiser",
        "window_function", "one of \"hann\", \"cheb\", \"kaiser\"");
    require(p.padding > 0, "padding", "> 0");
    require(p.template_size >= 1, "template_size", ">= 1");
    require(p.gsl_sigma > 0, "gsl_sigma", "> 0");
    require(p.num_hog_channels_used >= 1 && p.num_hog_channels_used <= 32, "num_hog_channels_used",
            "in 1..32 (OpenCV's HOG has 32 channels)");
    require(p.filter_lr >= 0 && p.filter_lr <= 1, "filter_lr", "in [0, 1]");
    require(p.weights_lr >= 0 && p.weights_lr <= 1, "weights_lr", "in [0, 1]");
    require(p.admm_iterations >= 1, "admm_iterations", ">= 1");
    require(p.histogram_bins >= 1, "histogram_bins", ">= 1");
    require(p.histogram_lr >= 0 && p.histogram_lr <= 1, "histogram_lr", "in [0, 1]");
    require(p.background_ratio >= 1, "background_ratio", ">= 1");
    require(p.number_of_scales >= 1 && p.number_of_scales % 2 == 1, "number_of_scales",
            "odd and >= 1");
    require(p.scale_sigma_factor > 0, "scale_sigma_factor", "> 0");
    require(p.scale_model_max_area > 0, "scale_model_max_area", "> 0");
    require(p.scale_lr >= 0 && p.scale_lr <= 1, "scale_lr", "in [0, 1]");
    require(p.scale_step > 1, "scale_step", "> 1");
    return p;
}

}  // namespace

// OpenCV 4.6 also has hog_orientations and hog_clip, which its CSRT code never reads; they are
// not exposed, so that setting them cannot look as if it did something.
const ParameterTable<Params>& CsrtParameterTable() {
    static const ParameterTable<Params> table(
        "opencv/csrt",
        {
            {"use_hog", &Params::use_hog, "HOG features"},
            {"use_color_names", &Params::use_color_names, "colour-names features"},
            {"use_gray", &Params::use_gray, "grey-level features"},
            {"use_rgb", &Params::use_rgb, "raw colour features"},
            {"use_channel_weights", &Params::use_channel_weights,
             "weight each feature channel by its reliability"},
            {"use_segmentation", &Params::use_segmentation,
             "constrain the filter with a colour-histogram foreground mask"},
            {"window_function", &Params::window_function, "\"hann\", \"cheb\" or \"kaiser\""},
            {"kaiser_alpha", &Params::kaiser_alpha, "Kaiser window shape (window_function kaiser)"},
            {"cheb_attenuation", &Params::cheb_attenuation,
             "Chebyshev window side-lobe attenuation, dB (window_function cheb)"},
            {"padding", &Params::padding,
             "search area = target size + padding * sqrt(target area), in target sizes"},
            {"template_size", &Params::template_size,
             "side of the square the search area is resized to at most, px"},
            {"gsl_sigma", &Params::gsl_sigma, "width of the desired Gaussian response, cells"},
            {"num_hog_channels_used", &Params::num_hog_channels_used, "HOG channels kept (of 32)"},
            {"filter_lr", &Params::filter_lr, "filter learning rate per frame"},
            {"weights_lr", &Params::weights_lr, "channel-weight learning rate per frame"},
            {"admm_iterations", &Params::admm_iterations, "ADMM iterations per filter update"},
            {"histogram_bins", &Params::histogram_bins,
             "bins per channel of the colour histograms"},
            {"histogram_lr", &Params::histogram_lr, "histogram learning rate per frame"},
            {"background_ratio", &Params::background_ratio,
             "background margin = target size / background_ratio on each side"},
            {"number_of_scales", &Params::number_of_scales, "scales searched (odd)"},
            {"scale_sigma_factor", &Params::scale_sigma_factor,
             "width of the desired scale response, relative"},
            {"scale_model_max_area", &Params::scale_model_max_area,
             "largest area of the scale-filter sample, px^2"},
            {"scale_lr", &Params::scale_lr, "scale-filter learning rate per frame"},
            {"scale_step", &Params::scale_step, "ratio between neighbouring scales"},
            {"psr_threshold", &Params::psr_threshold,
             "below this peak of the correlation response the target is reported absent (despite "
             "its name OpenCV compares the peak value, not a peak-to-sidelobe ratio)"},
        });
    return table;
}

const char* CsrtDefaultParametersJson() {
    static const std::string json = CsrtParameterTable().ToJson(Params());
    return json.c_str();
}

CsrtTracker::CsrtTracker(const std::string& parameters_json)
    : ModernOpenCvTracker(
          [params = Validated(CsrtParameterTable(),
                              CsrtParameterTable().Parse(parameters_json, Params()))] {
              return cv::Ptr<cv::Tracker>(cv::TrackerCSRT::create(params));
          },
          Training::kInInit) {}

}  // namespace rgbdbench::trackers
