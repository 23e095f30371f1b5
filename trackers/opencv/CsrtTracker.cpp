#include "CsrtTracker.h"

namespace rgbdbench::trackers {
namespace {

using Params = cv::TrackerCSRT::Params;

// Checks what the table's per-field limits cannot: rules across fields, and evenness.
Params Validated(const ParameterTable<Params>& table, const Params& p) {
    table.Require(p.use_hog || p.use_color_names || p.use_gray || p.use_rgb, "use_hog",
                  "true when use_color_names, use_gray and use_rgb are all false (no features "
                  "left)");
    table.Require(p.number_of_scales % 2 == 1, "number_of_scales", "odd");
    return p;
}

}  // namespace

// OpenCV 4.6 also has hog_orientations and hog_clip, which its CSRT code never reads; they are
// not exposed, so that setting them cannot look as if it did something.
const ParameterTable<Params>& CsrtParameterTable() {
    static const ParameterTable<Params> table(
        "opencv/csrt",
        {
            {"use_hog", &Params::use_hog, "HOG features, on/off"},
            {"use_color_names", &Params::use_color_names, "colour-names features, on/off"},
            {"use_gray", &Params::use_gray, "grey-level features, on/off"},
            {"use_rgb", &Params::use_rgb, "raw colour features, on/off"},
            {"use_channel_weights", &Params::use_channel_weights,
             "weight each feature channel by its reliability, on/off"},
            {"use_segmentation", &Params::use_segmentation,
             "constrain the filter with a colour-histogram foreground mask, on/off"},
            {"window_function", &Params::window_function, "cosine window applied to the features",
             OneOf({"hann", "cheb", "kaiser"})},
            {"kaiser_alpha", &Params::kaiser_alpha,
             "Kaiser window shape alpha, no unit (window_function kaiser)"},
            {"cheb_attenuation", &Params::cheb_attenuation,
             "Chebyshev window side-lobe attenuation, dB (window_function cheb)"},
            {"padding", &Params::padding,
             "search area = target size + padding * sqrt(target area), in target sizes", Above(0)},
            {"template_size", &Params::template_size,
             "side of the square the search area is resized to at most, px", AtLeast(1)},
            {"gsl_sigma", &Params::gsl_sigma, "width of the desired Gaussian response, cells",
             Above(0)},
            {"num_hog_channels_used", &Params::num_hog_channels_used,
             "HOG channels kept, of OpenCV's 32", Between(1, 32)},
            {"filter_lr", &Params::filter_lr, "filter learning rate, per frame", Between(0, 1)},
            {"weights_lr", &Params::weights_lr, "channel-weight learning rate, per frame",
             Between(0, 1)},
            {"admm_iterations", &Params::admm_iterations, "ADMM iterations per filter update",
             AtLeast(1)},
            {"histogram_bins", &Params::histogram_bins, "bins per channel of the colour histograms",
             AtLeast(1)},
            {"histogram_lr", &Params::histogram_lr, "histogram learning rate, per frame",
             Between(0, 1)},
            {"background_ratio", &Params::background_ratio,
             "background margin = target size / background_ratio on each side, no unit",
             AtLeast(1)},
            {"number_of_scales", &Params::number_of_scales, "scales searched (odd)", AtLeast(1)},
            {"scale_sigma_factor", &Params::scale_sigma_factor,
             "width of the desired scale response, relative to the scale count", Above(0)},
            {"scale_model_max_area", &Params::scale_model_max_area,
             "largest area of the scale-filter sample, px^2", Above(0)},
            {"scale_lr", &Params::scale_lr, "scale-filter learning rate, per frame", Between(0, 1)},
            {"scale_step", &Params::scale_step, "ratio between neighbouring scales, no unit",
             Above(1)},
            {"psr_threshold", &Params::psr_threshold,
             "below this peak of the correlation response the target is reported absent, no unit "
             "(despite its name OpenCV compares the peak value, not a peak-to-sidelobe ratio)"},
        });
    return table;
}

const char* CsrtDefaultParametersJson() {
    static const std::string json = CsrtParameterTable().ToJson(Params());
    return json.c_str();
}

const char* CsrtParameterSchemaJson() {
    static const std::string json = CsrtParameterTable().SchemaJson(Params());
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
