// create() rejects bad parameter JSON with a message that names the key, and accepts every key
// it lists as known.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "PluginLibrary.h"
#include "PluginPaths.h"

namespace rgbdbench::tests {
namespace {

struct BadParametersCase {
    const char* plugin_path;
    const char* type;
    const char* parameters;
    std::vector<std::string> message_contains;  // each must appear in create()'s error
};

void PrintTo(const BadParametersCase& c, std::ostream* os) { *os << c.type << " " << c.parameters; }

class BadParameters : public ::testing::TestWithParam<BadParametersCase> {};

TEST_P(BadParameters, AreRejectedByCreateNamingTheKey) {
    const BadParametersCase& c = GetParam();
    const PluginLibrary plugin(c.plugin_path);
    const TrackerInstance instance(plugin.Table(), c.type, c.parameters);
    ASSERT_FALSE(instance.Created());
    EXPECT_EQ(instance.CreateStatus(), RGBDBENCH_BAD_PARAMETERS) << instance.CreateError();
    for (const std::string& part : c.message_contains)
        EXPECT_NE(instance.CreateError().find(part), std::string::npos)
            << "'" << part << "' missing from: " << instance.CreateError();
}

const char* const kOpenCv = kOpenCvPluginPath;
const char* const kExample = kExamplePluginPath;

INSTANTIATE_TEST_SUITE_P(
    UnknownKey, BadParameters,
    ::testing::Values(
        BadParametersCase{kOpenCv,
                          "csrt",
                          R"({"foo": 1})",
                          {"unknown parameter 'foo' for opencv/csrt; known: use_hog, "}},
        BadParametersCase{kOpenCv,
                          "kcf",
                          R"({"detect_thresh": 0.3, "sigmaa": 0.2})",
                          {"unknown parameter 'sigmaa' for opencv/kcf; known: detect_thresh"}},
        BadParametersCase{kOpenCv,
                          "mosse",
                          R"({"padding": 2})",
                          {"unknown parameter 'padding' for opencv/mosse; known: (none)"}},
        // Present in OpenCV's Params, but read by nothing in OpenCV: not exposed.
        BadParametersCase{kOpenCv, "csrt", R"({"hog_clip": 0.2})", {"'hog_clip'"}},
        BadParametersCase{kOpenCv, "kcf", R"({"compress_feature": true})", {"'compress_feature'"}},
        BadParametersCase{kExample,
                          "template_matcher",
                          R"({"radius": 5})",
                          {"unknown parameter 'radius' for example/template_matcher",
                           "search_radius_px", "match_threshold"}}));

INSTANTIATE_TEST_SUITE_P(
    WrongType, BadParameters,
    ::testing::Values(
        BadParametersCase{kOpenCv, "csrt", R"({"padding": "3"})", {"'padding'", "number"}},
        BadParametersCase{kOpenCv, "csrt", R"({"use_hog": 1})", {"'use_hog'", "true or false"}},
        BadParametersCase{
            kOpenCv, "csrt", R"({"admm_iterations": 2.5})", {"'admm_iterations'", "integer"}},
        BadParametersCase{kOpenCv, "csrt", R"({"window_function": 3})", {"'window_function'"}},
        BadParametersCase{kOpenCv, "kcf", R"({"resize": "yes"})", {"'resize'"}},
        BadParametersCase{kOpenCv, "kcf", R"({"max_patch_size": 1e12})", {"'max_patch_size'"}},
        BadParametersCase{kOpenCv, "kcf", R"({"sigma": null})", {"'sigma'"}},
        BadParametersCase{kOpenCv, "kcf", R"({"desc_pca": 2})", {"'desc_pca'"}},
        BadParametersCase{kExample,
                          "template_matcher",
                          R"({"search_radius_px": "ten"})",
                          {"'search_radius_px'", "integer"}},
        BadParametersCase{
            kExample, "template_matcher", R"({"search_radius_px": 7.5})", {"'search_radius_px'"}},
        BadParametersCase{kExample,
                          "template_matcher",
                          R"({"match_threshold": "high"})",
                          {"'match_threshold'", "number"}}));

INSTANTIATE_TEST_SUITE_P(
    BadValue, BadParameters,
    ::testing::Values(
        BadParametersCase{
            kOpenCv, "csrt", R"({"number_of_scales": 32})", {"'number_of_scales'", "odd"}},
        BadParametersCase{
            kOpenCv, "csrt", R"({"window_function": "hamming"})", {"'window_function'", "hann"}},
        BadParametersCase{kOpenCv,
                          "csrt",
                          R"({"use_hog": false, "use_color_names": false, "use_gray": false})",
                          {"'use_hog'", "no features"}},
        BadParametersCase{kOpenCv, "csrt", R"({"background_ratio": 0})", {"'background_ratio'"}},
        // CUSTOM needs a feature-extractor callback that JSON cannot carry.
        BadParametersCase{
            kOpenCv, "kcf", R"({"desc_pca": "custom"})", {"'desc_pca'", "\"gray+cn\""}},
        BadParametersCase{kOpenCv,
                          "kcf",
                          R"({"desc_pca": "gray", "compressed_size": 2})",
                          {"'compressed_size'", "1..1"}},
        BadParametersCase{
            kOpenCv, "kcf", R"({"desc_pca": "none", "desc_npca": "none"})", {"'desc_npca'"}},
        BadParametersCase{
            kExample, "template_matcher", R"({"search_radius_px": 0})", {"'search_radius_px'"}},
        BadParametersCase{
            kExample, "template_matcher", R"({"match_threshold": 1.5})", {"'match_threshold'"}}));

INSTANTIATE_TEST_SUITE_P(
    NotAJsonObject, BadParameters,
    ::testing::Values(
        BadParametersCase{kOpenCv, "csrt", R"({"padding": )", {"opencv/csrt", "JSON"}},
        BadParametersCase{kOpenCv, "kcf", R"([1, 2])", {"opencv/kcf", "object"}},
        BadParametersCase{kOpenCv, "mosse", R"(3)", {"opencv/mosse", "object"}},
        BadParametersCase{kExample,
                          "template_matcher",
                          R"({"match_threshold": )",
                          {"example/template_matcher", "JSON"}},
        BadParametersCase{kExample, "template_matcher", R"([0.5])", {"example/template_matcher"}}));

// The keys the unknown-key message lists as known are exactly those of the default JSON, and
// each one, set alone to its default, is accepted.
TEST(Parameters, KnownKeysAreTheDefaultKeysAndEachIsAccepted) {
    const PluginLibrary plugin(kOpenCvPluginPath);
    for (const char* type : {"csrt", "kcf"}) {
        SCOPED_TRACE(type);
        const nlohmann::json defaults =
            nlohmann::json::parse(plugin.FindType(type)->default_parameters);
        const TrackerInstance rejected(plugin.Table(), type, R"({"not_a_key": 0})");
        const std::string message = rejected.CreateError();
        const size_t known_at = message.find("known: ");
        ASSERT_NE(known_at, std::string::npos) << message;
        std::set<std::string> known;
        std::stringstream list(message.substr(known_at + 7));
        for (std::string key; std::getline(list >> std::ws, key, ',');) known.insert(key);

        std::set<std::string> default_keys;
        for (const auto& [key, value] : defaults.items()) {
            default_keys.insert(key);
            const TrackerInstance alone(plugin.Table(), type, nlohmann::json{{key, value}}.dump());
            EXPECT_TRUE(alone.Created()) << key << ": " << alone.CreateError();
        }
        EXPECT_EQ(known, default_keys);
        EXPECT_GE(known.size(), 10u);
    }
}

// White space around the JSON (as a pretty-printing harness would send it) is not an error.
TEST(Parameters, WhiteSpaceAroundTheJsonIsAccepted) {
    const PluginLibrary example(kExamplePluginPath);
    const TrackerInstance matcher(example.Table(), "template_matcher",
                                  "\n  {\n    \"search_radius_px\": 8\n  }\n");
    EXPECT_TRUE(matcher.Created()) << matcher.CreateError();
    const PluginLibrary opencv(kOpenCvPluginPath);
    const TrackerInstance csrt(opencv.Table(), "csrt", "\n  {\"padding\": 2.5}\n");
    EXPECT_TRUE(csrt.Created()) << csrt.CreateError();
}

}  // namespace
}  // namespace rgbdbench::tests
