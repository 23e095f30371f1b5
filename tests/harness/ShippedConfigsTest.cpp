// Every config shipped in configs/ stays valid as the plugins change: it parses, and each of its
// trackers expands into variants whose parameters the built plugins accept (an ablation config
// naming a renamed parameter fails here, not in a user's run). Dataset folders are not needed.
#include <gtest/gtest.h>

#include <filesystem>

#include "harness/config/ExperimentConfig.h"
#include "harness/eval/PublishedResults.h"
#include "harness/plugin/PluginRegistry.h"
#include "harness/run/Variant.h"

namespace rgbdbench::harness {
namespace {

namespace fs = std::filesystem;

TEST(ShippedConfigs, ParseAndExpandAgainstTheBuiltPlugins) {
    const PluginRegistry registry({RGBDBENCH_PLUGIN_DIR});
    int configs = 0;
    for (const auto& entry : fs::directory_iterator(RGBDBENCH_CONFIGS_DIR)) {
        if (entry.path().extension() != ".json") continue;
        SCOPED_TRACE(entry.path().string());
        ++configs;
        const ExperimentConfig config = ReadExperimentConfig(entry.path());
        const std::vector<Variant> variants = ExpandVariants(config, registry);
        EXPECT_FALSE(variants.empty());
        for (const std::string& reference : config.published)
            EXPECT_FALSE(ReadPublishedTable(ParsePublishedReference(reference)).rows.empty());
    }
    EXPECT_GE(configs, 8);
}

TEST(ShippedConfigs, TheAblationIsThreeNamedPointsOfOneOtrEntry) {
    const PluginRegistry registry({RGBDBENCH_PLUGIN_DIR});
    const ExperimentConfig config =
        ReadExperimentConfig(fs::path(RGBDBENCH_CONFIGS_DIR) / "paper_ablation.json");
    std::vector<std::string> names;
    for (const Variant& v : ExpandVariants(config, registry))
        if (v.plugin->Name() == "otr") names.push_back(v.name);
    EXPECT_EQ(names, (std::vector<std::string>{"OTR", "OTR-VS", "OTR-3D-VS"}));
}

}  // namespace
}  // namespace rgbdbench::harness
