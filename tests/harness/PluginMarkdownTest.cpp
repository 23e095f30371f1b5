// The parameter tables of docs/ as `rgbdbench plugins --markdown` renders them.
#include "harness/plugin/PluginMarkdown.h"

#include <gtest/gtest.h>

#include "harness/common/Error.h"

namespace rgbdbench::harness {
namespace {

using nlohmann::json;

json OnePlugin(json type) {
    return json::array({{{"plugin", "p"},
                         {"version", "1"},
                         {"file", "/x/libp.so"},
                         {"tracker_types", json::array({type})}}});
}

TEST(PluginMarkdown, DefaultsOnlyGiveKeyOrderAndTheJsonType) {
    const json type = {{"type", "t"},
                       {"description", "a tracker"},
                       {"defaults", {{"zeta", true}, {"alpha", 1.5}, {"n", 3}, {"path", "a|b"}}}};
    EXPECT_EQ(PluginsMarkdown(OnePlugin(type), "p"), "### `p/t`\n\n"
                                                     "a tracker\n\n"
                                                     "| parameter | default | type |\n"
                                                     "| --- | --- | --- |\n"
                                                     "| `alpha` | `1.5` | number |\n"
                                                     "| `n` | `3` | integer |\n"
                                                     "| `path` | `\"a\\|b\"` | string |\n"
                                                     "| `zeta` | `true` | bool |\n");
}

TEST(PluginMarkdown, SchemaGivesItsOrderRangesChoicesAndDescriptions) {
    const json type = {{"type", "t"},
                       {"description", "a tracker"},
                       {"defaults", {{"rate", 0.02}, {"mode", "fast"}, {"cells", 4}}},
                       {"schema", json::array({{{"key", "rate"},
                                                {"type", "number"},
                                                {"default", 0.02},
                                                {"min", 0.0},
                                                {"max", 1.0},
                                                {"description", "learning rate"}},
                                               {{"key", "mode"},
                                                {"type", "string"},
                                                {"default", "fast"},
                                                {"choices", {"fast", "slow"}},
                                                {"description", "speed"}},
                                               {{"key", "cells"},
                                                {"type", "integer"},
                                                {"min", 1},
                                                {"description", "cell size, px"}}})}};
    EXPECT_EQ(PluginsMarkdown(OnePlugin(type), "p"),
              "### `p/t`\n\n"
              "a tracker\n\n"
              "| parameter | default | type | range | description |\n"
              "| --- | --- | --- | --- | --- |\n"
              "| `rate` | `0.02` | number | `0.0` .. `1.0` | learning rate |\n"
              "| `mode` | `\"fast\"` | string | `\"fast\"`, `\"slow\"` | speed |\n"
              "| `cells` | `4` | integer | >= `1` | cell size, px |\n");
}

TEST(PluginMarkdown, UnknownPluginIsAnErrorListingTheFoundOnes) {
    const json type = {{"type", "t"}, {"description", ""}, {"defaults", json::object()}};
    try {
        PluginsMarkdown(OnePlugin(type), "otr");
        FAIL() << "no exception";
    } catch (const Error& e) {
        EXPECT_STREQ(e.what(), "no plugin named 'otr' (found: p)");
    }
    EXPECT_NE(PluginsMarkdown(OnePlugin(type), "").find("### `p/t`"), std::string::npos);
}

}  // namespace
}  // namespace rgbdbench::harness
