// example/template_matcher: the smallest tracker worth benchmarking, written to be copied.
//
// On the first frame it cuts out the target as a grey-level template. On every later frame it
// compares that template with each position up to search_radius_px away from where it last saw
// the target, by normalised cross-correlation (NCC: 1 = identical up to brightness and contrast,
// 0 = unrelated), and moves to the best one. If even the best NCC is below match_threshold it
// reports the target absent and stays where it was, so it can pick the target up again when it
// comes back. No scale change, no model update: replace Init/Update with your own algorithm.
#pragma once

#include <opencv2/core.hpp>
#include <rgbdbench/plugin.hpp>
#include <string>

namespace example {

// The tracker's parameters. Each default is defined here, once; the default-parameter JSON the
// harness shows is written from a default-constructed TemplateMatcherParameters.
struct TemplateMatcherParameters {
    int search_radius_px = 20;  // how far (in x and in y) the target may move between frames
    // Best NCC (-1..1) below which the target is reported absent. The target's appearance
    // drifts away from the fixed template, so this is low: on PTB's bag1 (scored against DAL's
    // boxes) success@0.5 is 0.70 with 0.2 but 0.11 with 0.5, which calls the target absent on
    // most frames. Raise it to report occlusions sooner.
    double match_threshold = 0.2;
};

// The accepted ranges (inclusive), used by the parser and published in the schema.
constexpr int kMinSearchRadiusPx = 1;
constexpr double kMinMatchThreshold = -1.0, kMaxMatchThreshold = 1.0;

// Reads a JSON object such as {"search_radius_px": 30}; missing keys keep their default.
// Throws rgbdbench::BadParameters naming the key on an unknown key, a wrong type or a bad value.
TemplateMatcherParameters ParseTemplateMatcherParameters(const std::string& json);

// The parameters as a JSON object, e.g. {"search_radius_px": 20, "match_threshold": 0.2}.
std::string ToJson(const TemplateMatcherParameters& parameters);

// The default-parameter JSON for the plugin table (valid for the life of the library).
const char* TemplateMatcherDefaultParametersJson();

// The parameter schema for the plugin table (see RgbdbenchTrackerType in plugin_abi.h): each
// parameter's key, type, default, range and a one-line description with the unit.
const char* TemplateMatcherParameterSchemaJson();

class TemplateMatcher final : public rgbdbench::Tracker {
public:
    // The harness passes the "parameters" object of the config entry as JSON text.
    explicit TemplateMatcher(const std::string& parameters_json);

    void Init(const RgbdbenchFrame& frame, const RgbdbenchBox& box) override;
    rgbdbench::TrackResult Update(const RgbdbenchFrame& frame) override;

private:
    TemplateMatcherParameters parameters_;
    cv::Mat template_;        // grey levels of the target in the first frame
    cv::Point position_;      // top-left pixel of the template where the target was last seen
    cv::Point2d box_offset_;  // initial box's top-left minus the template's (sub-pixel part)
    cv::Size2d box_size_;     // size of the initial box, reported unchanged
};

}  // namespace example
