// The built plugin as the harness sees it: dlopen, the C table, a synthetic sequence.
#include <dlfcn.h>
#include <gtest/gtest.h>
#include <rgbdbench/plugin_abi.h>

#include <cmath>
#include <string>

#include "SyntheticImages.h"

namespace rgbdbench::otr {
namespace {

const RgbdbenchPlugin* LoadPlugin() {
    static void* handle = dlopen(RGBDBENCH_OTR_PLUGIN_PATH, RTLD_NOW | RTLD_LOCAL);
    if (handle == nullptr) return nullptr;
    auto entry = reinterpret_cast<RgbdbenchPluginEntry>(dlsym(handle, RGBDBENCH_PLUGIN_ENTRY_NAME));
    return entry ? entry() : nullptr;
}

TEST(OtrPlugin, OffersTheOtrTypeAndRejectsAnUnknownKeyByName) {
    const RgbdbenchPlugin* plugin = LoadPlugin();
    ASSERT_NE(plugin, nullptr) << dlerror();
    EXPECT_EQ(plugin->abi_version, static_cast<uint32_t>(RGBDBENCH_ABI_VERSION));
    EXPECT_STREQ(plugin->plugin_name, "otr");
    ASSERT_EQ(plugin->tracker_type_count, 1);
    EXPECT_STREQ(plugin->tracker_types[0].name, "otr");
    char error[512] = "";
    RgbdbenchInstance* none = nullptr;
    EXPECT_EQ(plugin->create("otr", "{\"admm_iters\": 4}", &none, error, sizeof(error)),
              RGBDBENCH_BAD_PARAMETERS);
    EXPECT_EQ(none, nullptr);
    EXPECT_NE(std::string(error).find("'admm_iters'"), std::string::npos) << error;
}

TEST(OtrPlugin, TracksAMovingSquareThroughTheAbi) {
    const RgbdbenchPlugin* plugin = LoadPlugin();
    ASSERT_NE(plugin, nullptr);
    char error[512] = "";
    RgbdbenchInstance* tracker = nullptr;
    ASSERT_EQ(plugin->create("otr", plugin->tracker_types[0].default_parameters, &tracker, error,
                             sizeof(error)),
              RGBDBENCH_OK)
        << error;
    const cv::Size size(320, 240);
    auto at = [](int i) { return cv::Point2d(50 + 3.0 * i, 60 + 1.5 * i); };
    testing::Scene s = testing::RenderSquare(size, at(0).x, at(0).y, 40, true);
    RgbdbenchFrame f = testing::MakeFrame(s.rgb, s.depth, 0);
    ASSERT_EQ(plugin->init(tracker, &f, RgbdbenchBox{at(0).x, at(0).y, 40, 40}), RGBDBENCH_OK)
        << plugin->last_error(tracker);
    RgbdbenchResult r{};
    for (int i = 1; i < 40; ++i) {
        s = testing::RenderSquare(size, at(i).x, at(i).y, 40, true);
        f = testing::MakeFrame(s.rgb, s.depth, i);
        ASSERT_EQ(plugin->update(tracker, &f, &r), RGBDBENCH_OK) << plugin->last_error(tracker);
        ASSERT_EQ(r.present, 1) << "frame " << i;
        EXPECT_NEAR(r.box.x + r.box.w / 2, at(i).x + 20, 4.0) << "frame " << i;
        EXPECT_NEAR(r.box.y + r.box.h / 2, at(i).y + 20, 4.0) << "frame " << i;
    }
    // 6 of the 2D tracker, 9 of the pre-image, 3 of the snapshots, the verdict's rule.
    ASSERT_EQ(r.diagnostic_count, 19);
    EXPECT_STREQ(r.diagnostic_names[1], "q_t");
    EXPECT_STREQ(r.diagnostic_names[9], "icp_model_coverage");
    EXPECT_STREQ(r.diagnostic_names[14], "preimage_restarted");
    EXPECT_STREQ(r.diagnostic_names[15], "snapshot_count");
    EXPECT_STREQ(r.diagnostic_names[16], "redetecting");
    EXPECT_EQ(r.diagnostic_values[16], 0.0);
    EXPECT_STREQ(r.diagnostic_names[17], "snapshot_adopted");
    EXPECT_STREQ(r.diagnostic_names[18], "verdict_rule");
    EXPECT_EQ(r.diagnostic_values[18], 0.0) << "tracked";
    plugin->destroy(tracker);
}

}  // namespace
}  // namespace rgbdbench::otr
