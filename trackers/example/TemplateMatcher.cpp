#include "TemplateMatcher.h"

#include <charconv>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace example {
namespace {

const char* const kName = "example/template_matcher";  // how messages name this tracker

// A view of the frame's colour image as an OpenCV matrix, without copying. The harness gives
// R,G,B bytes (in that order) with rows rgb_stride_bytes apart; the memory is the harness's and
// valid only during the current call, so never keep this Mat.
cv::Mat RgbView(const RgbdbenchFrame& frame) {
    if (frame.rgb == nullptr || frame.width <= 0 || frame.height <= 0)
        throw std::invalid_argument("template_matcher needs a colour image");
    return cv::Mat(frame.height, frame.width, CV_8UC3, const_cast<uint8_t*>(frame.rgb),
                   static_cast<size_t>(frame.rgb_stride_bytes));
}

// Grey levels of one region of the frame (only that region is converted).
cv::Mat GreyRegion(const RgbdbenchFrame& frame, const cv::Rect& region) {
    cv::Mat grey;
    cv::cvtColor(RgbView(frame)(region), grey, cv::COLOR_RGB2GRAY);  // RGB, not OpenCV's BGR
    return grey;
}

// Depth in millimetres at pixel (x, y); 0 where it is missing or the frame has no depth.
double DepthAt(const RgbdbenchFrame& frame, int x, int y) {
    if (frame.depth == nullptr || x < 0 || y < 0 || x >= frame.width || y >= frame.height)
        return 0.0;
    return rgbdbench::DepthRow(frame, y)[x];
}

std::string Number(double value) {
    char text[32];
    return std::string(text, std::to_chars(text, text + sizeof(text), value).ptr);
}

}  // namespace

// OpenCV reads the JSON (cv::FileStorage), so the plugin needs no other library. Its JSON reader
// has two quirks: it rejects text that starts with white space (trimmed below) and it reads
// true/false as the integers 1/0. Prefer a JSON library such as nlohmann-json if you have one.
TemplateMatcherParameters ParseTemplateMatcherParameters(const std::string& json) {
    const size_t start = json.find_first_not_of(" \t\r\n");
    cv::FileStorage storage;
    try {
        storage.open(
            start == std::string::npos ? json : json.substr(start),
            cv::FileStorage::READ | cv::FileStorage::MEMORY | cv::FileStorage::FORMAT_JSON);
    } catch (const cv::Exception& e) {
        throw rgbdbench::BadParameters(std::string("parameters for ") + kName +
                                       " are not a valid JSON object: " + e.msg);
    }
    const cv::FileNode root = storage.root();
    if (!storage.isOpened() || !root.isMap())
        throw rgbdbench::BadParameters(std::string("parameters for ") + kName +
                                       " must be a JSON object");

    TemplateMatcherParameters p;  // start from the defaults
    for (const cv::FileNode& node : root) {
        const std::string key = node.name();
        const auto wrong = [&](const char* expected) {
            return rgbdbench::BadParameters("parameter '" + key + "' for " + kName + " must be " +
                                            expected);
        };
        if (key == "search_radius_px") {
            if (!node.isInt()) throw wrong("an integer");
            p.search_radius_px = static_cast<int>(node);
            if (p.search_radius_px < kMinSearchRadiusPx)
                throw wrong((">= " + std::to_string(kMinSearchRadiusPx)).c_str());
        } else if (key == "match_threshold") {
            if (!node.isInt() && !node.isReal()) throw wrong("a number");
            p.match_threshold = static_cast<double>(node);
            if (!(p.match_threshold >= kMinMatchThreshold &&
                  p.match_threshold <= kMaxMatchThreshold))
                throw wrong(
                    ("in [" + Number(kMinMatchThreshold) + ", " + Number(kMaxMatchThreshold) + "]")
                        .c_str());
        } else {
            throw rgbdbench::BadParameters("unknown parameter '" + key + "' for " + kName +
                                           "; known: search_radius_px, match_threshold");
        }
    }
    return p;
}

std::string ToJson(const TemplateMatcherParameters& p) {
    return "{\"search_radius_px\": " + std::to_string(p.search_radius_px) +
           ", \"match_threshold\": " + Number(p.match_threshold) + "}";
}

const char* TemplateMatcherDefaultParametersJson() {
    static const std::string json = ToJson(TemplateMatcherParameters());
    return json.c_str();
}

const char* TemplateMatcherParameterSchemaJson() {
    const TemplateMatcherParameters defaults;
    static const std::string json =
        "[{\"key\": \"search_radius_px\", \"type\": \"integer\", \"default\": " +
        std::to_string(defaults.search_radius_px) +
        ", \"min\": " + std::to_string(kMinSearchRadiusPx) +
        ", \"description\": \"how far the target may move between frames, in x and in y, px\"}, "
        "{\"key\": \"match_threshold\", \"type\": \"number\", \"default\": " +
        Number(defaults.match_threshold) + ", \"min\": " + Number(kMinMatchThreshold) +
        ", \"max\": " + Number(kMaxMatchThreshold) +
        ", \"description\": \"best NCC below which the target is reported absent, no unit\"}]";
    return json.c_str();
}

TemplateMatcher::TemplateMatcher(const std::string& parameters_json)
    : parameters_(ParseTemplateMatcherParameters(parameters_json)) {}

// Exceptions are fine here: plugin.hpp catches them at the C boundary and the harness shows
// the message (the run of this sequence then fails with that error).
void TemplateMatcher::Init(const RgbdbenchFrame& frame, const RgbdbenchBox& box) {
    const cv::Rect image(0, 0, frame.width, frame.height);
    // The template is the part of the box inside the image, rounded to whole pixels.
    const cv::Point top_left(cvRound(box.x), cvRound(box.y));
    const cv::Point bottom_right(cvRound(box.x + box.w), cvRound(box.y + box.h));
    const cv::Rect patch = cv::Rect(top_left, bottom_right) & image;
    if (patch.width < 2 || patch.height < 2)
        throw std::invalid_argument("the initial box does not cover 2x2 pixels of the image");

    template_ = GreyRegion(frame, patch);
    cv::Scalar mean, stddev;
    cv::meanStdDev(template_, mean, stddev);
    if (stddev[0] == 0.0)
        throw std::invalid_argument("the initial patch is uniform: nothing to match");

    position_ = patch.tl();
    box_offset_ = cv::Point2d(box.x, box.y) - cv::Point2d(patch.tl());
    box_size_ = cv::Size2d(box.w, box.h);
}

rgbdbench::TrackResult TemplateMatcher::Update(const RgbdbenchFrame& frame) {
    if (template_.empty()) throw std::logic_error("update before a successful init");

    // Every top-left position within search_radius_px of the last one, plus the template's extent,
    // clipped to the image. It always holds the template at position_, so matchTemplate has at
    // least one position to score.
    const int r = parameters_.search_radius_px;
    const cv::Rect window =
        cv::Rect(position_.x - r, position_.y - r, template_.cols + 2 * r, template_.rows + 2 * r) &
        cv::Rect(0, 0, frame.width, frame.height);
    if (window.width < template_.cols || window.height < template_.rows)
        throw std::runtime_error("the frame is smaller than the template");

    cv::Mat ncc;  // ncc(y, x): NCC with the template's top-left at window.tl() + (x, y)
    cv::matchTemplate(GreyRegion(frame, window), template_, ncc, cv::TM_CCOEFF_NORMED);
    double best = 0.0;
    cv::Point best_at;
    cv::minMaxLoc(ncc, nullptr, &best, nullptr, &best_at);

    // Below the threshold: absent, and stay put. The NCC is still the confidence (the ABI allows
    // any number; larger = more certain), which is what long-term Pr/Re curves sweep over.
    const bool found = best >= parameters_.match_threshold;
    if (found) position_ = window.tl() + best_at;

    rgbdbench::TrackResult result =
        found
            ? rgbdbench::TrackResult::At({position_.x + box_offset_.x, position_.y + box_offset_.y,
                                          box_size_.width, box_size_.height},
                                         best)
            : rgbdbench::TrackResult::Absent(best);
    // Diagnostics: optional named numbers, the same names every frame, kept with the results.
    // This one shows how to read depth: the depth at the centre of the (last known) box.
    result.diagnostics.emplace_back(
        "centre_depth_mm",
        DepthAt(frame, cvFloor(position_.x + box_offset_.x + box_size_.width / 2),
                cvFloor(position_.y + box_offset_.y + box_size_.height / 2)));
    return result;
}

}  // namespace example
