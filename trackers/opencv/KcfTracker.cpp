#include "KcfTracker.h"

namespace rgbdbench::trackers {
namespace {

using Params = cv::TrackerKCF::Params;

// OpenCV's descriptor bit masks by name. TrackerKCF::CUSTOM is left out on purpose: it only
// means something with a feature-extractor callback (setFeatureExtractor), which a JSON config
// cannot supply; without one OpenCV silently ignores it.
const std::vector<std::pair<std::string, int>>& DescriptorChoices() {
    static const std::vector<std::pair<std::string, int>> choices = {
        {"none", 0},
        {"gray", cv::TrackerKCF::GRAY},
        {"cn", cv::TrackerKCF::CN},
        {"gray+cn", cv::TrackerKCF::GRAY | cv::TrackerKCF::CN},
    };
    return choices;
}

// Feature channels of a descriptor mask: grey 1, colour names 10.
int Channels(int mask) {
    return ((mask & cv::TrackerKCF::GRAY) ? 1 : 0) + ((mask & cv::TrackerKCF::CN) ? 10 : 0);
}

// Checks what the table's per-field limits cannot (rules across fields), and what OpenCV
// would otherwise turn into an assertion, a crash or a silent no-op.
Params Validated(const ParameterTable<Params>& table, const Params& p) {
    table.Require(p.desc_pca != 0 || p.desc_npca != 0, "desc_npca",
                  "other than \"none\" when desc_pca is \"none\" (no features left)");
    if (p.desc_pca != 0)
        table.Require(
            p.compressed_size >= 1 && p.compressed_size <= Channels(p.desc_pca), "compressed_size",
            ("in 1.." + std::to_string(Channels(p.desc_pca)) + ", the channels of desc_pca"));
    return p;
}

}  // namespace

// OpenCV 4.6 also has compress_feature, which its KCF code never reads (compression is on
// whenever desc_pca is not "none"); it is not exposed, so setting it cannot look as if it did
// something.
const ParameterTable<Params>& KcfParameterTable() {
    static const ParameterTable<Params> table(
        "opencv/kcf",
        {
            {"detect_thresh", &Params::detect_thresh,
             "below this peak of the response the target is reported absent, no unit"},
            {"sigma", &Params::sigma, "Gaussian kernel bandwidth, no unit", Above(0)},
            {"lambda", &Params::lambda, "regularisation, no unit", AtLeast(0)},
            {"interp_factor", &Params::interp_factor, "model learning rate, per frame",
             Between(0, 1)},
            {"output_sigma_factor", &Params::output_sigma_factor,
             "width of the desired response, relative to sqrt(target area)", Above(0)},
            {"pca_learning_rate", &Params::pca_learning_rate,
             "learning rate of the feature compression, per frame", Between(0, 1)},
            {"resize", &Params::resize,
             "halve the image when the target exceeds max_patch_size, on/off"},
            {"split_coeff", &Params::split_coeff,
             "keep the filter as numerator and denominator, on/off"},
            {"wrap_kernel", &Params::wrap_kernel, "wrap the kernel values around, on/off"},
            {"max_patch_size", &Params::max_patch_size,
             "target area above which resize halves the image, px^2", AtLeast(1)},
            {"compressed_size", &Params::compressed_size,
             "channels after PCA compression of desc_pca (at most its channels: gray 1, cn 10)",
             AtLeast(1)},
            {"desc_pca", NamedChoice<Params>{&Params::desc_pca, DescriptorChoices()},
             "features that are PCA-compressed"},
            {"desc_npca", NamedChoice<Params>{&Params::desc_npca, DescriptorChoices()},
             "features used uncompressed"},
        });
    return table;
}

const char* KcfDefaultParametersJson() {
    static const std::string json = KcfParameterTable().ToJson(Params());
    return json.c_str();
}

const char* KcfParameterSchemaJson() {
    static const std::string json = KcfParameterTable().SchemaJson(Params());
    return json.c_str();
}

KcfTracker::KcfTracker(const std::string& parameters_json)
    : ModernOpenCvTracker(
          [params = Validated(KcfParameterTable(),
                              KcfParameterTable().Parse(parameters_json, Params()))] {
              return cv::Ptr<cv::Tracker>(cv::TrackerKCF::create(params));
          },
          Training::kInFirstUpdate) {}

}  // namespace rgbdbench::trackers
