// The plugin tables as the harness reads them: ABI version, names, tracker types and their
// default-parameter JSON; and, for the OpenCV plugin, that those defaults are OpenCV's own.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <opencv2/tracking.hpp>
#include <set>
#include <string>

#include "PluginLibrary.h"
#include "PluginPaths.h"

namespace rgbdbench::tests {
namespace {

std::set<std::string> TypeNames(const RgbdbenchPlugin& table) {
    std::set<std::string> names;
    for (int i = 0; i < table.tracker_type_count; ++i) names.insert(table.tracker_types[i].name);
    return names;
}

nlohmann::json Defaults(const PluginLibrary& plugin, const std::string& type) {
    const RgbdbenchTrackerType* t = plugin.FindType(type);
    if (t == nullptr) throw std::runtime_error("no tracker type " + type);
    return nlohmann::json::parse(t->default_parameters);
}

TEST(PluginTable, OpenCvPluginOffersCsrtKcfMosse) {
    const PluginLibrary plugin(kOpenCvPluginPath);
    EXPECT_EQ(plugin.Table().abi_version, RGBDBENCH_ABI_VERSION);
    EXPECT_EQ(plugin.Table().struct_size, sizeof(RgbdbenchPlugin));
    EXPECT_EQ(plugin.Table().tracker_type_size, sizeof(RgbdbenchTrackerType));
    EXPECT_STREQ(plugin.Table().plugin_name, "opencv");
    EXPECT_STRNE(plugin.Table().plugin_version, "");
    EXPECT_EQ(TypeNames(plugin.Table()), (std::set<std::string>{"csrt", "kcf", "mosse"}));
}

TEST(PluginTable, ExamplePluginOffersTemplateMatcher) {
    const PluginLibrary plugin(kExamplePluginPath);
    EXPECT_EQ(plugin.Table().abi_version, RGBDBENCH_ABI_VERSION);
    EXPECT_STREQ(plugin.Table().plugin_name, "example");
    EXPECT_EQ(TypeNames(plugin.Table()), (std::set<std::string>{"template_matcher"}));
    EXPECT_EQ(Defaults(plugin, "template_matcher"),
              nlohmann::json::parse(R"({"search_radius_px": 20, "match_threshold": 0.2})"));
}

// Every type's default JSON is an object, has a description, and is accepted by create().
TEST(PluginTable, DefaultParametersParseAndAreAccepted) {
    for (const char* path : {kOpenCvPluginPath, kExamplePluginPath}) {
        const PluginLibrary plugin(path);
        ASSERT_GT(plugin.Table().tracker_type_count, 0) << path;
        for (int i = 0; i < plugin.Table().tracker_type_count; ++i) {
            const RgbdbenchTrackerType& type = plugin.Table().tracker_types[i];
            SCOPED_TRACE(std::string(plugin.Table().plugin_name) + "/" + type.name);
            EXPECT_STRNE(type.description, "");
            const nlohmann::json defaults = nlohmann::json::parse(type.default_parameters);
            EXPECT_TRUE(defaults.is_object());
            const TrackerInstance instance(plugin.Table(), type.name, type.default_parameters);
            EXPECT_TRUE(instance.Created()) << instance.CreateError();
        }
    }
}

TEST(PluginTable, UnknownTrackerTypeIsRefusedByName) {
    const PluginLibrary plugin(kOpenCvPluginPath);
    const TrackerInstance instance(plugin.Table(), "tld", "{}");
    EXPECT_FALSE(instance.Created());
    EXPECT_EQ(instance.CreateStatus(), RGBDBENCH_ERROR);  // not the parameters' fault
    EXPECT_NE(instance.CreateError().find("'tld'"), std::string::npos) << instance.CreateError();
}

// The defaults are read from OpenCV's default-constructed Params, so they must equal it exactly
// (float -> JSON -> float).
TEST(PluginTable, CsrtDefaultsAreOpenCvs) {
    const PluginLibrary plugin(kOpenCvPluginPath);
    const nlohmann::json d = Defaults(plugin, "csrt");
    const cv::TrackerCSRT::Params cv;
    EXPECT_EQ(d.at("padding").get<float>(), cv.padding);
    EXPECT_EQ(d.at("template_size").get<float>(), cv.template_size);
    EXPECT_EQ(d.at("filter_lr").get<float>(), cv.filter_lr);
    EXPECT_EQ(d.at("psr_threshold").get<float>(), cv.psr_threshold);
    EXPECT_EQ(d.at("scale_step").get<float>(), cv.scale_step);
    EXPECT_EQ(d.at("kaiser_alpha").get<float>(), cv.kaiser_alpha);
    EXPECT_EQ(d.at("number_of_scales").get<int>(), cv.number_of_scales);
    EXPECT_EQ(d.at("admm_iterations").get<int>(), cv.admm_iterations);
    EXPECT_EQ(d.at("use_hog").get<bool>(), cv.use_hog);
    EXPECT_EQ(d.at("use_rgb").get<bool>(), cv.use_rgb);
    EXPECT_EQ(d.at("use_segmentation").get<bool>(), cv.use_segmentation);
    EXPECT_EQ(d.at("window_function").get<std::string>(), cv.window_function);
    // Written as the shortest decimal, not as the float's binary expansion.
    EXPECT_NE(std::string(plugin.FindType("csrt")->default_parameters).find("\"filter_lr\":0.02"),
              std::string::npos);
}

TEST(PluginTable, KcfDefaultsAreOpenCvs) {
    const PluginLibrary plugin(kOpenCvPluginPath);
    const nlohmann::json d = Defaults(plugin, "kcf");
    const cv::TrackerKCF::Params cv;
    EXPECT_EQ(d.at("detect_thresh").get<float>(), cv.detect_thresh);
    EXPECT_EQ(d.at("sigma").get<float>(), cv.sigma);
    EXPECT_EQ(d.at("lambda").get<float>(), cv.lambda);
    EXPECT_EQ(d.at("interp_factor").get<float>(), cv.interp_factor);
    EXPECT_EQ(d.at("output_sigma_factor").get<float>(), cv.output_sigma_factor);
    EXPECT_EQ(d.at("resize").get<bool>(), cv.resize);
    EXPECT_EQ(d.at("max_patch_size").get<int>(), cv.max_patch_size);
    EXPECT_EQ(d.at("compressed_size").get<int>(), cv.compressed_size);
    ASSERT_EQ(cv.desc_pca, cv::TrackerKCF::CN);
    ASSERT_EQ(cv.desc_npca, cv::TrackerKCF::GRAY);
    EXPECT_EQ(d.at("desc_pca"), "cn");
    EXPECT_EQ(d.at("desc_npca"), "gray");
}

TEST(PluginTable, MosseHasNoParameters) {
    const PluginLibrary plugin(kOpenCvPluginPath);
    EXPECT_EQ(Defaults(plugin, "mosse"), nlohmann::json::object());
}

}  // namespace
}  // namespace rgbdbench::tests
