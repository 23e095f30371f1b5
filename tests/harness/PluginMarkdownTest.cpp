// The parameter tables of docs/ as `rgbdbench plugins --markdown` renders them.
#include "harness/plugin/PluginMarkdown.h"

#include <gtest/gtest.h>

#include "harness/common/Error.h"
#include "harness/plugin/ParameterSchema.h"
#include "harness/plugin/PluginRegistry.h"

namespace rgbdbench::harness {
namespace {

TEST(PluginMarkdown, DefaultsOnlyGiveKeyOrderAndTheJsonType) {
    TrackerTypeInfo type;
    type.name = "t";
    type.description = "a tracker";
    type.default_parameters = R"({"zeta": true, "alpha": 1.5, "n": 3, "path": "a|b"})";
    EXPECT_EQ(TrackerTypeMarkdown("p", type), "### `p/t`\n\n"
                                              "a tracker\n\n"
                                              "| parameter | default | type |\n"
                                              "| --- | --- | --- |\n"
                                              "| `alpha` | `1.5` | number |\n"
                                              "| `n` | `3` | integer |\n"
                                              "| `path` | `\"a\\|b\"` | string |\n"
                                              "| `zeta` | `true` | boolean |\n");
}

TEST(PluginMarkdown, SchemaGivesItsOrderRangesChoicesAndDescriptions) {
    TrackerTypeInfo type;
    type.name = "t";
    type.description = "a tracker";
    type.default_parameters = R"({"rate": 0.02, "mode": "fast", "cells": 4})";
    type.has_schema = true;
    type.schema = ParseParameterSchema(
        R"([{"key": "rate", "type": "number", "default": 0.02, "min": 0, "max": 1,
             "description": "learning rate"},
            {"key": "mode", "type": "string", "default": "fast", "choices": ["fast", "slow"],
             "description": "speed | quality"},
            {"key": "cells", "type": "integer", "default": 4, "min": 1,
             "description": "cell size, px"}])",
        nlohmann::json::parse(type.default_parameters));
    EXPECT_EQ(TrackerTypeMarkdown("p", type),
              "### `p/t`\n\n"
              "a tracker\n\n"
              "| parameter | default | type and range | description |\n"
              "| --- | --- | --- | --- |\n"
              "| `rate` | `0.02` | number in [0, 1] | learning rate |\n"
              "| `mode` | `\"fast\"` | string, one of \"fast\", \"slow\" | speed \\| quality |\n"
              "| `cells` | `4` | integer >= 1 | cell size, px |\n");
}

// The plugins of the build: every type of the named one, and an error listing them otherwise.
TEST(PluginMarkdown, NamesAPluginOfTheRegistryOrSaysWhichExist) {
    const PluginRegistry registry({RGBDBENCH_PLUGIN_DIR});
    const std::string example = PluginsMarkdown(registry.Plugins(), "example");
    EXPECT_EQ(example.rfind("### `example/template_matcher`", 0), 0u) << example;
    EXPECT_EQ(example.find("### `opencv/"), std::string::npos);
    EXPECT_NE(PluginsMarkdown(registry.Plugins(), "").find("### `opencv/csrt`"), std::string::npos);
    try {
        PluginsMarkdown(registry.Plugins(), "nope");
        FAIL() << "no exception";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("no plugin named 'nope' (found: "), std::string::npos);
        EXPECT_NE(std::string(e.what()).find("example"), std::string::npos);
    }
}

}  // namespace
}  // namespace rgbdbench::harness
