#include <gtest/gtest.h>

#include "TestData.h"
#include "harness/common/Error.h"
#include "harness/config/ExperimentConfig.h"
#include "harness/plugin/Plugin.h"
#include "harness/plugin/PluginRegistry.h"
#include "harness/plugin/TrackerInstance.h"
#include "harness/run/Variant.h"

namespace rgbdbench::harness {
namespace {

std::string LoadError(const std::string& path) {
    try {
        Plugin::Load(path);
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

TEST(Plugin, RefusesAnotherAbiVersionNamingBoth) {
    const std::string error = LoadError(RGBDBENCH_WRONG_ABI_PLUGIN);
    EXPECT_NE(error.find("plugin built against rgbdbench plugin ABI version " +
                         std::to_string(RGBDBENCH_ABI_VERSION + 41) + ", this harness speaks version " +
                         std::to_string(RGBDBENCH_ABI_VERSION)),
              std::string::npos)
        << error;
    EXPECT_NE(error.find("WrongAbiPlugin"), std::string::npos) << error;
}

TEST(Plugin, RefusesALibraryWithoutTheEntrySymbol) {
    EXPECT_NE(LoadError(RGBDBENCH_NO_ENTRY_PLUGIN).find("not an rgbdbench plugin (no exported 'rgbdbench_plugin_entry'"),
              std::string::npos);
    EXPECT_NE(LoadError("/no/such/libx.so").find("plugin file not found"), std::string::npos);
}

TEST(PluginRegistry, FindsTheBuiltPluginsAndExplainsMisses) {
    const PluginRegistry registry({RGBDBENCH_PLUGIN_DIR});
    const auto opencv = registry.Find("opencv");
    EXPECT_EQ(opencv->FindTrackerType("csrt").name, "csrt");
    EXPECT_EQ(opencv->BinaryHash().size(), 16u);
    EXPECT_NO_THROW(registry.Find("example"));
    try {
        registry.Find("nope");
        FAIL();
    } catch (const Error& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find("no plugin named 'nope'; found:"), std::string::npos);
        EXPECT_NE(message.find("opencv"), std::string::npos);
    }
    try {
        opencv->FindTrackerType("siamese");
        FAIL();
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("it offers: csrt, kcf, mosse"), std::string::npos) << e.what();
    }
}

TEST(TrackerInstance, CreateFailureCarriesThePluginMessage) {
    const PluginRegistry registry({RGBDBENCH_PLUGIN_DIR});
    try {
        TrackerInstance instance(registry.Find("example"), "template_matcher", "{\"radius\": 3}");
        FAIL();
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("example/template_matcher: create failed: unknown parameter 'radius'"),
                  std::string::npos)
            << e.what();
    }
}

ExperimentConfig ConfigWithTracker(const std::string& tracker_json) {
    return ParseExperimentConfig(
        nlohmann::json::parse(R"({"name": "t", "datasets": [{"path": "d"}], "trackers": [)" +
                              tracker_json + "]}"),
        "/cfg/x.json");
}

TEST(Variant, SweepExpandsIntoAGridOfNamedVariants) {
    const PluginRegistry registry({RGBDBENCH_PLUGIN_DIR});
    const auto variants = ExpandVariants(
        ConfigWithTracker(R"({"name": "TM", "plugin": "example", "type": "template_matcher",
                              "parameters": {"match_threshold": 0.4},
                              "sweep": {"search_radius_px": [8, 16]}})"),
        registry);
    ASSERT_EQ(variants.size(), 2u);
    EXPECT_EQ(variants[0].name, "TM[search_radius_px=8]");
    EXPECT_EQ(variants[1].id, "TM_search_radius_px-16_");
    EXPECT_EQ(variants[1].parameters.at("search_radius_px"), 16);
    EXPECT_DOUBLE_EQ(variants[1].parameters.at("match_threshold").get<double>(), 0.4);
}

TEST(Variant, ListSweepGivesOneVariantPerPointWithItsName) {
    const PluginRegistry registry({RGBDBENCH_PLUGIN_DIR});
    const auto variants = ExpandVariants(
        ConfigWithTracker(R"({"name": "TM", "plugin": "example", "type": "template_matcher",
                              "parameters": {"match_threshold": 0.4},
                              "sweep": [{"name": "TM-wide", "parameters": {"search_radius_px": 32}},
                                        {"parameters": {"search_radius_px": 8}},
                                        {"name": "TM-default"}]})"),
        registry);
    ASSERT_EQ(variants.size(), 3u);
    EXPECT_EQ(variants[0].name, "TM-wide");
    EXPECT_EQ(variants[0].parameters.at("search_radius_px"), 32);
    EXPECT_EQ(variants[0].overrides.at("search_radius_px"), 32);
    EXPECT_EQ(variants[1].name, "TM[search_radius_px=8]");
    EXPECT_EQ(variants[2].name, "TM-default");
    EXPECT_FALSE(variants[2].overrides.contains("search_radius_px"));
    for (const auto& v : variants)  // the entry's shared parameters reach every point
        EXPECT_DOUBLE_EQ(v.parameters.at("match_threshold").get<double>(), 0.4);
}

TEST(Variant, JobParametersFillInThePlaceholdersOfStringParameters) {
    Variant variant;
    variant.id = "OTR-VS";
    variant.parameters = {{"export_model_path", "/out/{variant}/{dataset}/{sequence}.ply"},
                          {"note", "no braces"}, {"padding", 3}};
    const nlohmann::json p = JobParameters(variant, "synth", "book_turn");
    EXPECT_EQ(p.at("export_model_path"), "/out/OTR-VS/synth/book_turn.ply");
    EXPECT_EQ(p.at("note"), "no braces");
    EXPECT_EQ(p.at("padding"), 3);
    variant.parameters = {{"export_model_path", "/out/{seqence}.ply"}};
    try {
        JobParameters(variant, "synth", "book_turn");
        FAIL() << "a misspelt placeholder must not become a file name";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("parameter 'export_model_path'"), std::string::npos);
        EXPECT_NE(std::string(e.what()).find("'{seqence}'; the placeholders are {variant}, {dataset} and {sequence}"),
                  std::string::npos)
            << e.what();
    }
    variant.parameters = {{"x", "open {brace"}};
    EXPECT_THROW(JobParameters(variant, "d", "s"), Error);
}

TEST(Variant, UnknownOrMistypedParametersNameTheJsonPath) {
    const PluginRegistry registry({RGBDBENCH_PLUGIN_DIR});
    auto error_of = [&](const std::string& tracker) {
        try {
            ExpandVariants(ConfigWithTracker(tracker), registry);
        } catch (const Error& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    EXPECT_NE(error_of(R"({"plugin": "example", "type": "template_matcher", "parameters": {"radius": 1}})")
                  .find("trackers[0].parameters.radius: unknown parameter of example/template_matcher (known: "),
              std::string::npos);
    EXPECT_NE(error_of(R"({"plugin": "example", "type": "template_matcher", "sweep": {"radius": [1]}})")
                  .find("trackers[0].sweep.radius[0]: unknown parameter"),
              std::string::npos);
    EXPECT_NE(error_of(R"({"plugin": "example", "type": "template_matcher", "sweep": [{"parameters": {"radius": 1}}]})")
                  .find("trackers[0].sweep[0].parameters.radius: unknown parameter"),
              std::string::npos);
    EXPECT_NE(error_of(R"({"plugin": "example", "type": "template_matcher", "sweep": [{"name": "A"}, {"name": "A"}]})")
                  .find("a second tracker variant named 'A'"),
              std::string::npos);
    EXPECT_NE(error_of(R"({"plugin": "example", "type": "template_matcher", "parameters": {"search_radius_px": "8"}})")
                  .find("trackers[0].parameters.search_radius_px: expected integer"),
              std::string::npos);
    EXPECT_NE(error_of(R"({"plugin": "nope", "type": "x"})").find("trackers[0].plugin: no plugin named 'nope'"),
              std::string::npos);
    EXPECT_NE(error_of(R"({"plugin": "example", "type": "x"})").find("trackers[0].type: plugin 'example'"),
              std::string::npos);
    EXPECT_NE(error_of(R"({"plugin": "example", "type": "template_matcher"}, {"plugin": "example", "type": "template_matcher"})")
                  .find("a second tracker variant named 'example/template_matcher'"),
              std::string::npos);
}

TEST(Variant, AMisspeltPlaceholderIsAConfigErrorWithItsJsonPath) {
    const PluginRegistry registry({RGBDBENCH_PLUGIN_DIR});
    try {
        ExpandVariants(
            ConfigWithTracker(
                R"({"plugin": "otr", "type": "otr", "parameters": {"export_model_path": "/m/{seqence}.ply"}})"),
            registry);
        FAIL() << "a misspelt placeholder must be refused when the config is read";
    } catch (const Error& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find(".json: trackers[0]: variant 'otr/otr': parameter 'export_model_path'"),
                  std::string::npos)
            << what;
        EXPECT_NE(what.find("'{seqence}'"), std::string::npos) << what;
    }
}

}  // namespace
}  // namespace rgbdbench::harness
