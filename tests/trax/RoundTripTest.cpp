// The round trip: rgbdbench's TraX client (the "trax" plugin) -> `rgbdbench trax-server` ->
// a C++ plugin gives exactly the boxes, confidences and diagnostics of that plugin's own run,
// whichever image format carries the frames.
#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>

#include "TestData.h"
#include "harness/config/ExperimentConfig.h"
#include "harness/results/ResultStore.h"
#include "harness/run/ExperimentRunner.h"

namespace rgbdbench::harness {
namespace {

using testing::SyntheticSequenceSpec;
using testing::TemporaryFolder;

std::string ViaServer(const std::string& name, const std::string& plugin, const std::string& type,
                      const std::string& image_format, const std::string& server_options) {
    return R"({"name": ")" + name +
           R"(", "plugin": "trax", "type": "trax", "parameters": {"command": [")" +
           std::string(RGBDBENCH_CLI) + R"(", "--plugin-dir", ")" + RGBDBENCH_PLUGIN_DIR +
           R"(", "trax-server", "--plugin", ")" + plugin + R"(", "--type", ")" + type + "\"" +
           server_options + R"(], "image_format": ")" + image_format + R"("}})";
}

class RoundTripTest : public ::testing::Test {
protected:
    JobResult Result(const std::string& variant, const std::string& sequence) {
        const ResultStore store(dir_.Path() / "out");
        std::optional<JobResult> result = store.ReadJob(store.JobPath(variant, "data", sequence));
        if (!result) throw std::runtime_error("no result for " + variant);
        EXPECT_TRUE(result->ok) << variant << ": " << result->error;
        return *result;
    }

    void ExpectSame(const JobResult& direct, const JobResult& relayed) {
        ASSERT_EQ(direct.boxes.size(), relayed.boxes.size());
        for (size_t i = 0; i < direct.boxes.size(); ++i) {
            SCOPED_TRACE("frame index " + std::to_string(i) + " of " + relayed.variant);
            ASSERT_EQ(direct.boxes[i].has_value(), relayed.boxes[i].has_value());
            if (direct.boxes[i]) {
                EXPECT_EQ(direct.boxes[i]->x, relayed.boxes[i]->x);
                EXPECT_EQ(direct.boxes[i]->y, relayed.boxes[i]->y);
                EXPECT_EQ(direct.boxes[i]->w, relayed.boxes[i]->w);
                EXPECT_EQ(direct.boxes[i]->h, relayed.boxes[i]->h);
            }
            EXPECT_EQ(direct.confidence[i], relayed.confidence[i]);
        }
        for (const auto& [name, values] : direct.diagnostics) {
            ASSERT_TRUE(relayed.diagnostics.count(name)) << name;
            for (size_t i = 1; i < values.size(); ++i)
                EXPECT_EQ(values[i], relayed.diagnostics.at(name)[i]) << name;
        }
    }

    TemporaryFolder dir_{"trax-round-trip"};
    PluginRegistry registry_{{RGBDBENCH_PLUGIN_DIR}};
};

TEST_F(RoundTripTest, ClientServerAndPluginGiveThePluginsOwnBoxesExactly) {
    // A target that moves and leaves the template matcher's search window (absent frames), on
    // raw PTB depth (bit-rotated: sent decoded) and corrected depth (sent as the file).
    SyntheticSequenceSpec moving, raw;
    moving.name = "moving";
    moving.frames = 14;
    moving.shift_x_px = 5;
    raw.name = "raw";
    raw.frames = 10;
    raw.raw_ptb_depth = true;
    testing::WritePtbSequence(dir_.Path() / "data", moving);
    testing::WritePtbSequence(dir_.Path() / "data", raw);
    const std::string trackers =
        std::string(
            R"({"name": "TM", "plugin": "example", "type": "template_matcher", "parameters": {"search_radius_px": 4}},)") +
        R"({"name": "KCF", "plugin": "opencv", "type": "kcf"},)" +
        ViaServer("TM_path", "example", "template_matcher", "auto",
                  R"(, "--parameters", "{\"search_radius_px\": 4}")") +
        "," +
        ViaServer("TM_memory", "example", "template_matcher", "memory",
                  R"(, "--parameters", "{\"search_radius_px\": 4}")") +
        "," +
        ViaServer("TM_buffer", "example", "template_matcher", "buffer",
                  R"(, "--parameters", "{\"search_radius_px\": 4}")") +
        "," + ViaServer("KCF_colour_only", "opencv", "kcf", "auto", R"(, "--channels", "color")");
    testing::WriteText(
        dir_.Path() / "exp.json",
        R"({"name": "e", "output": "out", "jobs": 2, "profiles": ["ptb"], "datasets": [{"path": "data"}], "trackers": [)" +
            trackers + "]}");
    std::ostringstream log;
    const RunSummary summary =
        RunExperiment(ReadExperimentConfig(dir_.Path() / "exp.json"), registry_, {}, log);
    ASSERT_EQ(summary.jobs_failed, 0) << (summary.failures.empty() ? "" : summary.failures[0]);
    for (const std::string sequence : {"moving", "raw"}) {
        const JobResult tm = Result("TM", sequence);
        for (const std::string relay : {"TM_path", "TM_memory", "TM_buffer"})
            ExpectSame(tm, Result(relay, sequence));
        ExpectSame(Result("KCF", sequence), Result("KCF_colour_only", sequence));
    }
    // The test means something: the matcher lost the fast target on some frames.
    const JobResult tm = Result("TM", "moving");
    EXPECT_LT(std::count_if(tm.boxes.begin(), tm.boxes.end(),
                            [](const auto& b) { return b.has_value(); }),
              static_cast<long>(tm.boxes.size()));
}

}  // namespace
}  // namespace rgbdbench::harness
