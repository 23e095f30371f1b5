#include <gtest/gtest.h>

#include <tuple>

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
                         std::to_string(RGBDBENCH_ABI_VERSION + 41) +
                         ", this harness speaks version " + std::to_string(RGBDBENCH_ABI_VERSION)),
              std::string::npos)
        << error;
    EXPECT_NE(error.find("WrongAbiPlugin"), std::string::npos) << error;
}

TEST(Plugin, RefusesALibraryWithoutTheEntrySymbol) {
    EXPECT_NE(LoadError(RGBDBENCH_NO_ENTRY_PLUGIN)
                  .find("not an rgbdbench plugin (no exported 'rgbdbench_plugin_entry'"),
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
        EXPECT_NE(std::string(e.what()).find("it offers: csrt, kcf, mosse"), std::string::npos)
            << e.what();
    }
}

// A plugin built for ABI version 1 (its own copy of the old table) is refused, not run through
// a compatibility layer, and the message names both versions and says what to do.
TEST(Plugin, RefusesAVersion1PluginNamingBothVersions) {
    const std::string error = LoadError(RGBDBENCH_ABI_V1_PLUGIN);
    EXPECT_NE(error.find("plugin built against rgbdbench plugin ABI version 1, this harness speaks "
                         "version 2; rebuild the plugin against the current rgbdbench headers"),
              std::string::npos)
        << error;
    EXPECT_NE(error.find("AbiV1Plugin"), std::string::npos) << error;
}

TEST(Plugin, RefusesASchemaThatContradictsTheDefaults) {
    const std::string error = LoadError(RGBDBENCH_BAD_SCHEMA_PLUGIN);
    EXPECT_NE(error.find("BadSchemaPlugin"), std::string::npos) << error;
    EXPECT_NE(
        error.find("tracker type 'idle': parameter schema[0] ('radius_px'): default 5 differs "
                   "from the default parameters' 3"),
        std::string::npos)
        << error;
}

// The built plugins load without complaint, and the example's and OpenCV's publish schemas
// that the loader accepted (same keys as their defaults, defaults within their limits).
TEST(PluginRegistry, TheBuiltPluginsPublishValidSchemas) {
    const PluginRegistry registry({RGBDBENCH_PLUGIN_DIR});
    EXPECT_TRUE(registry.LoadErrors().empty());
    for (const auto& [plugin, type, count] :
         {std::tuple{"example", "template_matcher", 2}, std::tuple{"opencv", "csrt", 25},
          std::tuple{"opencv", "kcf", 13}, std::tuple{"opencv", "mosse", 0}}) {
        const TrackerTypeInfo& info = registry.Find(plugin)->FindTrackerType(type);
        EXPECT_TRUE(info.has_schema) << type;
        EXPECT_EQ(info.schema.size(), static_cast<size_t>(count)) << type;
    }
    const TrackerTypeInfo& csrt = registry.Find("opencv")->FindTrackerType("csrt");
    EXPECT_EQ(ParameterProblem(*csrt.FindParameter("window_function"), "hamming"),
              R"(must be one of "hann", "cheb", "kaiser", got "hamming")");
    EXPECT_EQ(ParameterProblem(*csrt.FindParameter("padding"), 0), "must be > 0, got 0");
    EXPECT_EQ(DescribeRange(*csrt.FindParameter("num_hog_channels_used")), "integer in [1, 32]");
}

TEST(TrackerInstance, BadParametersAreReportedAsSuch) {
    const PluginRegistry registry({RGBDBENCH_PLUGIN_DIR});
    try {
        TrackerInstance instance(registry.Find("example"), "template_matcher", "{\"radius\": 3}");
        FAIL();
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("example/template_matcher: rejected its parameters: "
                                             "unknown parameter 'radius'"),
                  std::string::npos)
            << e.what();
    }
    try {
        TrackerInstance instance(registry.Find("opencv"), "siamese", "{}");
        FAIL();
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("opencv/siamese: create failed: unknown tracker type"),
                  std::string::npos)
            << e.what();
    }
    const auto misbehaving = Plugin::Load(RGBDBENCH_MISBEHAVING_PLUGIN);
    try {
        TrackerInstance instance(misbehaving, "strict", "{\"level\":2}");
        FAIL();
    } catch (const Error& e) {
        EXPECT_NE(
            std::string(e.what()).find("misbehaving/strict: rejected its parameters: "
                                       "parameter 'level' for misbehaving/strict: 2 is refused"),
            std::string::npos)
            << e.what();
    }
}

TEST(ParameterSchema, IsReadCheckedAndEnforced) {
    const auto misbehaving = Plugin::Load(RGBDBENCH_MISBEHAVING_PLUGIN);
    const TrackerTypeInfo& strict = misbehaving->FindTrackerType("strict");
    ASSERT_TRUE(strict.has_schema);
    ASSERT_EQ(strict.schema.size(), 1u);
    const ParameterSpec& level = strict.schema[0];
    EXPECT_EQ(level.key, "level");
    EXPECT_EQ(level.type, "integer");
    EXPECT_EQ(level.default_value, 1);
    EXPECT_EQ(level.min, 0.0);
    EXPECT_EQ(level.max, 3.0);
    EXPECT_EQ(ParameterProblem(level, 3), "");
    EXPECT_EQ(ParameterProblem(level, 4), "must be <= 3, got 4");
    EXPECT_EQ(ParameterProblem(level, -1), "must be >= 0, got -1");
    EXPECT_EQ(ParameterProblem(level, 1.5), "must be an integer, got 1.5");
    EXPECT_EQ(DescribeRange(level), "integer in [0, 3]");
    EXPECT_FALSE(misbehaving->FindTrackerType("slow").has_schema);

    const nlohmann::json defaults = {{"mode", "a"}, {"rate", 0.5}};
    const auto parse = [&](const std::string& text) {
        try {
            ParseParameterSchema(text, defaults);
        } catch (const Error& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    const std::string good =
        R"([{"key": "mode", "type": "string", "default": "a", "choices": ["a", "b"], "description": "mode"},
            {"key": "rate", "type": "number", "default": 0.5, "exclusive_min": 0, "max": 1, "description": "rate, 1/frame"}])";
    EXPECT_EQ(parse(good), "");
    const auto schema = ParseParameterSchema(good, defaults);
    EXPECT_EQ(ParameterProblem(schema[0], "c"), R"(must be one of "a", "b", got "c")");
    EXPECT_EQ(ParameterProblem(schema[1], 0), "must be > 0, got 0");
    EXPECT_EQ(ParameterProblem(schema[1], 1), "");
    EXPECT_EQ(DescribeRange(schema[1]), "number <= 1 > 0");
    EXPECT_EQ(parse("{}"), "parameter schema must be a JSON array, got object");
    EXPECT_EQ(parse(R"([{"key": "mode", "type": "string", "default": "a", "description": "m"}])"),
              "parameter schema has no entry for the default parameter 'rate'");
    EXPECT_NE(parse(R"([{"key": "mode", "type": "text", "default": "a", "description": "m"}])")
                  .find("type 'text' is not one of"),
              std::string::npos);
    EXPECT_NE(
        parse(
            R"([{"key": "mode", "type": "string", "default": "a", "min": 0, "description": "m"}])")
            .find("'min' is only for integer and number parameters"),
        std::string::npos);
    EXPECT_NE(
        parse(
            R"([{"key": "rate", "type": "number", "default": 0.5, "max": 0.25, "description": "r"},
                        {"key": "mode", "type": "string", "default": "a", "description": "m"}])")
            .find("('rate'): the default must be <= 0.25"),
        std::string::npos);
    EXPECT_NE(parse(R"([{"key": "mode", "type": "string", "default": "a", "description": "m"},
                        {"key": "mode", "type": "string", "default": "a", "description": "m"}])")
                  .find("listed twice"),
              std::string::npos);
    EXPECT_NE(
        parse(
            R"([{"key": "mode", "type": "string", "default": "a", "description": "m", "unit": "px"}])")
            .find("unknown field 'unit'"),
        std::string::npos);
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
                          {"note", "no braces"},
                          {"padding", 3}};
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
        EXPECT_NE(std::string(e.what()).find(
                      "'{seqence}'; the placeholders are {variant}, {dataset} and {sequence}"),
                  std::string::npos)
            << e.what();
    }
    variant.parameters = {{"x", "open {brace"}};
    EXPECT_THROW(JobParameters(variant, "d", "s"), Error);
}

TEST(Variant, AValueOutsideTheSchemaIsAConfigErrorWithItsJsonPath) {
    const PluginRegistry registry(
        {RGBDBENCH_PLUGIN_DIR, std::filesystem::path(RGBDBENCH_MISBEHAVING_PLUGIN).parent_path()});
    try {
        ExpandVariants(ConfigWithTracker(R"({"plugin": "misbehaving", "type": "strict",
                                             "sweep": {"level": [0, 7]}})"),
                       registry);
        FAIL();
    } catch (const Error& e) {
        EXPECT_NE(
            std::string(e.what()).find("/cfg/x.json: trackers[0].sweep.level[1]: must be <= 3, "
                                       "got 7 (misbehaving/strict: how strict, no unit)"),
            std::string::npos)
            << e.what();
    }
    EXPECT_EQ(ExpandVariants(ConfigWithTracker(R"({"plugin": "misbehaving", "type": "strict",
                                                   "parameters": {"level": 3}})"),
                             registry)
                  .size(),
              1u);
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
    EXPECT_NE(
        error_of(
            R"({"plugin": "example", "type": "template_matcher", "parameters": {"radius": 1}})")
            .find("trackers[0].parameters.radius: unknown parameter of example/template_matcher "
                  "(known: "),
        std::string::npos);
    EXPECT_NE(
        error_of(R"({"plugin": "example", "type": "template_matcher", "sweep": {"radius": [1]}})")
            .find("trackers[0].sweep.radius[0]: unknown parameter"),
        std::string::npos);
    EXPECT_NE(
        error_of(
            R"({"plugin": "example", "type": "template_matcher", "sweep": [{"parameters": {"radius": 1}}]})")
            .find("trackers[0].sweep[0].parameters.radius: unknown parameter"),
        std::string::npos);
    EXPECT_NE(
        error_of(
            R"({"plugin": "example", "type": "template_matcher", "sweep": [{"name": "A"}, {"name": "A"}]})")
            .find("a second tracker variant named 'A'"),
        std::string::npos);
    EXPECT_NE(
        error_of(
            R"({"plugin": "example", "type": "template_matcher", "parameters": {"search_radius_px": "8"}})")
            .find("trackers[0].parameters.search_radius_px: expected integer"),
        std::string::npos);
    EXPECT_NE(error_of(R"({"plugin": "nope", "type": "x"})")
                  .find("trackers[0].plugin: no plugin named 'nope'"),
              std::string::npos);
    EXPECT_NE(
        error_of(R"({"plugin": "example", "type": "x"})").find("trackers[0].type: plugin 'example'"),
        std::string::npos);
    EXPECT_NE(
        error_of(
            R"({"plugin": "example", "type": "template_matcher"}, {"plugin": "example", "type": "template_matcher"})")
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
