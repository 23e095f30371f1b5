// What ABI version 2 added, seen from a job's end: every frame's source files reach the plugin
// (with how the depth file is encoded), and a tracker may report any number of diagnostics.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "TestData.h"
#include "harness/config/ExperimentConfig.h"
#include "harness/dataset/Dataset.h"
#include "harness/results/ResultStore.h"
#include "harness/run/ExperimentRunner.h"

namespace rgbdbench::harness {
namespace {

namespace fs = std::filesystem;
using testing::SyntheticSequenceSpec;
using testing::TemporaryFolder;

class FrameSourceTest : public ::testing::Test {
protected:
    RunSummary Run(const std::string& trackers) {
        testing::WriteText(dir_.Path() / "exp.json",
                           R"({"name": "e", "output": "out", "jobs": 1, "profiles": ["ptb"],
                               "datasets": [{"path": "data"}], "trackers": [)" +
                               trackers + "]}");
        std::ostringstream log;
        return RunExperiment(ReadExperimentConfig(dir_.Path() / "exp.json"), registry_, {}, log);
    }

    TemporaryFolder dir_{"frame-source"};
    PluginRegistry registry_{{RGBDBENCH_PLUGIN_DIR}};
};

TEST_F(FrameSourceTest, EachFrameCarriesItsFilesAndTheirDepthEncoding) {
    SyntheticSequenceSpec raw, corrected;
    raw.name = "raw";
    raw.raw_ptb_depth = true;  // depth/ holds bit-rotated values
    corrected.name = "corrected";
    testing::WritePtbSequence(dir_.Path() / "data", raw);
    testing::WritePtbSequence(dir_.Path() / "data", corrected);
    const fs::path log = dir_.Path() / "paths.txt";
    const RunSummary summary =
        Run(R"({"name": "P", "plugin": ")" + std::string(RGBDBENCH_MISBEHAVING_PLUGIN) +
            R"(", "type": "path_recorder", "parameters": {"log": ")" + log.string() + R"("}})");
    ASSERT_EQ(summary.jobs_failed, 0);

    DatasetOptions options;
    options.path = dir_.Path() / "data";
    const std::vector<Sequence> sequences = LoadDataset(options);
    ASSERT_EQ(sequences.size(), 2u);
    std::ostringstream expected;
    for (const Sequence& s : sequences)  // jobs run in sequence order: corrected, raw
        for (int i = 0; i < s.FrameCount(); ++i)
            expected << i << " " << s.frames[i].rgb.string() << " " << s.frames[i].depth.string()
                     << " "
                     << (s.depth_encoding == DepthEncoding::kPtbBitRotated
                             ? RGBDBENCH_DEPTH_FILE_PTB_BIT_ROTATED
                             : RGBDBENCH_DEPTH_FILE_MILLIMETRES)
                     << "\n";
    std::ifstream in(log);
    std::stringstream got;
    got << in.rdbuf();
    EXPECT_EQ(got.str(), expected.str());
    // Both encodings occurred, and PTB's repeated frames name the same file twice.
    EXPECT_NE(got.str().find(" 1\n"), std::string::npos);
    EXPECT_NE(got.str().find(" 0\n"), std::string::npos);
    int repeats = 0;
    for (size_t i = 1; i < sequences[0].frames.size(); ++i)
        repeats += sequences[0].frames[i].rgb == sequences[0].frames[i - 1].rgb;
    EXPECT_GT(repeats, 0);
}

TEST_F(FrameSourceTest, MoreDiagnosticsThanVersion1AllowedAreAllStored) {
    SyntheticSequenceSpec spec;
    testing::WritePtbSequence(dir_.Path() / "data", spec);
    const RunSummary summary =
        Run(R"({"name": "D", "plugin": ")" + std::string(RGBDBENCH_MISBEHAVING_PLUGIN) +
            R"(", "type": "many_diagnostics"})");
    ASSERT_EQ(summary.jobs_failed, 0);
    const ResultStore store(dir_.Path() / "out");
    const auto result = store.ReadJob(store.JobPath("D", "data", spec.name));
    ASSERT_TRUE(result && result->ok);
    ASSERT_EQ(result->diagnostics.size(), 40u);
    const std::vector<double>& d39 = result->diagnostics.at("d39");
    ASSERT_EQ(d39.size(), static_cast<size_t>(spec.frames));
    EXPECT_TRUE(std::isnan(d39[0]));  // the initialisation frame reports none
    for (int i = 1; i < spec.frames; ++i) EXPECT_EQ(d39[i], 100.0 * i + 39) << i;
    EXPECT_EQ(result->diagnostics.at("d0")[5], 500.0);
}

}  // namespace
}  // namespace rgbdbench::harness
