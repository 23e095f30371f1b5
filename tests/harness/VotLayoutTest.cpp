// The same sequences in PTB and in VOT layout give the same frames and the same scores; a run's
// results written as the VOT toolkit's result files (text and binary, from the format's
// definition) score the same as the run itself.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <sstream>

#include "TestData.h"
#include "harness/common/Error.h"
#include "harness/config/ExperimentConfig.h"
#include "harness/dataset/Dataset.h"
#include "harness/dataset/FrameLoader.h"
#include "harness/dataset/VotRegion.h"
#include "harness/dataset/VotWriter.h"
#include "harness/eval/EvaluateRun.h"
#include "harness/results/ResultStore.h"
#include "harness/run/ExperimentRunner.h"

namespace rgbdbench::harness {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using testing::SyntheticSequenceSpec;
using testing::TemporaryFolder;
using ::testing::ThrowsMessage;

const std::vector<std::string> kProfiles = {"ptb", "vot_lt", "vot_lt_toolkit"};

class VotLayoutTest : public ::testing::Test {
protected:
    void SetUp() override {
        SyntheticSequenceSpec a, b;
        a.name = "alpha";
        a.raw_ptb_depth = true;  // bit-rotated depth: decoded when converted
        b.name = "beta";
        b.shift_x_px = -1;
        b.start_x = 90;
        b.repeat_frames = false;
        testing::WritePtbSequence(dir_.Path() / "ptb", a);
        testing::WritePtbSequence(dir_.Path() / "ptb", b);
        testing::WriteText(dir_.Path() / "ptb" / "categories.json",
                           R"({"alpha": ["rigid", "slow"], "beta": ["rigid", "fast"]})");
        DatasetOptions options;
        options.path = dir_.Path() / "ptb";
        std::ostringstream log;
        WriteVotDataset(LoadDataset(options), dir_.Path() / "vot", log);
    }

    // Runs TM and KCF on one dataset folder; returns the run folder.
    fs::path Run(const std::string& dataset) {
        const std::string name = "run_" + dataset;
        testing::WriteText(dir_.Path() / (name + ".json"), R"({"name": "e", "output": ")" + name +
                                                               R"(", "jobs": 2,
                               "profiles": ["ptb", "vot_lt", "vot_lt_toolkit"],
                               "datasets": [{"path": ")" + dataset +
                                                               R"("}], "trackers": [
                               {"name": "TM", "plugin": "example", "type": "template_matcher"},
                               {"name": "KCF", "plugin": "opencv", "type": "kcf"}]})");
        RunOptions options;
        std::ostringstream log;
        const RunSummary summary = RunExperiment(
            ReadExperimentConfig(dir_.Path() / (name + ".json")), registry_, options, log);
        EXPECT_EQ(summary.jobs_failed, 0) << (summary.failures.empty() ? "" : summary.failures[0]);
        return dir_.Path() / name;
    }

    TemporaryFolder dir_{"votlayout"};
    PluginRegistry registry_{{RGBDBENCH_PLUGIN_DIR}};
};

std::vector<Sequence> Load(const fs::path& path) {
    DatasetOptions options;
    options.path = path;
    return LoadDataset(options);
}

TEST_F(VotLayoutTest, ConversionKeepsEveryFrameBoxAndParameter) {
    const std::vector<Sequence> ptb = Load(dir_.Path() / "ptb");
    const std::vector<Sequence> vot = Load(dir_.Path() / "vot");
    ASSERT_EQ(ptb.size(), vot.size());
    for (size_t s = 0; s < ptb.size(); ++s) {
        SCOPED_TRACE(ptb[s].name);
        EXPECT_EQ(vot[s].dataset, "vot");
        EXPECT_EQ(vot[s].name, ptb[s].name);
        ASSERT_EQ(vot[s].FrameCount(), ptb[s].FrameCount());
        EXPECT_EQ(vot[s].frames[0].rgb.extension(), ".png");  // PTB's PNGs copied
        EXPECT_DOUBLE_EQ(vot[s].intrinsics.fx, ptb[s].intrinsics.fx);
        EXPECT_EQ(vot[s].intrinsics.cx, ptb[s].intrinsics.cx);
        EXPECT_EQ(vot[s].image_size.width, ptb[s].image_size.width);
        EXPECT_EQ(vot[s].init_box.x, ptb[s].init_box.x);
        ASSERT_EQ(vot[s].ground_truth.size(), ptb[s].ground_truth.size());
        for (size_t i = 0; i < ptb[s].ground_truth.size(); ++i) {
            ASSERT_EQ(vot[s].ground_truth[i].has_value(), ptb[s].ground_truth[i].has_value());
            if (ptb[s].ground_truth[i]) {
                EXPECT_EQ(vot[s].ground_truth[i]->y, ptb[s].ground_truth[i]->y);
            }
        }
        std::vector<std::string> categories = ptb[s].categories;
        std::sort(categories.begin(), categories.end());
        EXPECT_EQ(vot[s].categories, categories);
        FrameLoader from_ptb(ptb[s]), from_vot(vot[s]);
        for (int i = 0; i < ptb[s].FrameCount(); ++i) {
            const Frame a = from_ptb.Load(i), b = from_vot.Load(i);
            ASSERT_EQ(cv::norm(a.rgb, b.rgb, cv::NORM_INF), 0) << "frame " << i;
            ASSERT_EQ(cv::norm(a.depth, b.depth, cv::NORM_INF), 0) << "frame " << i;
        }
    }
    // Nothing is written over an existing dataset.
    std::ostringstream log;
    EXPECT_THAT([&] { WriteVotDataset(ptb, dir_.Path() / "vot", log); },
                ThrowsMessage<Error>(HasSubstr("exists and is not empty")));
}

void ExpectSameScores(const ExperimentEvaluation& a, const ExperimentEvaluation& b) {
    ASSERT_EQ(a.profiles.size(), b.profiles.size());
    for (size_t p = 0; p < a.profiles.size(); ++p) {
        ASSERT_EQ(a.profiles[p].variants.size(), b.profiles[p].variants.size());
        for (size_t v = 0; v < a.profiles[p].variants.size(); ++v) {
            const auto& x = a.profiles[p].variants[v].evaluation;
            const auto& y = b.profiles[p].variants[v].evaluation;
            SCOPED_TRACE(a.profiles[p].profile.name + " " + a.profiles[p].variants[v].variant);
            EXPECT_EQ(x.overall.success_rate, y.overall.success_rate);
            EXPECT_EQ(x.overall.auc, y.overall.auc);
            EXPECT_EQ(x.overall.precision, y.overall.precision);
            EXPECT_EQ(x.overall.lt_f, y.overall.lt_f);
            EXPECT_EQ(x.overall.lt_precision, y.overall.lt_precision);
            EXPECT_EQ(x.overall.lt_recall, y.overall.lt_recall);
            ASSERT_EQ(x.per_sequence.size(), y.per_sequence.size());
            for (const auto& [name, scores] : x.per_sequence) {
                EXPECT_EQ(scores.average_overlap, y.per_sequence.at(name).average_overlap) << name;
                EXPECT_EQ(scores.lt_f, y.per_sequence.at(name).lt_f) << name;
            }
            ASSERT_EQ(x.per_category.size(), y.per_category.size());
            for (const auto& [name, scores] : x.per_category)
                EXPECT_EQ(scores.auc, y.per_category.at(name).auc) << name;
        }
    }
}

TEST_F(VotLayoutTest, BothLayoutsGiveIdenticalScores) {
    const ExperimentEvaluation ptb = EvaluateRunFolder(Run("ptb"), {});
    const ExperimentEvaluation vot = EvaluateRunFolder(Run("vot"), {});
    ASSERT_EQ(ptb.profiles.size(), 3u);
    // The trackers do track (the comparison is not one of zeros).
    EXPECT_GT(ptb.profiles[0].variants[0].evaluation.overall.success_rate, 0.9);
    EXPECT_GT(ptb.profiles[2].variants[0].evaluation.overall.lt_f, 0.5);
    ExpectSameScores(ptb, vot);
}

// The VOT toolkit's text trajectory: frame 1 the initialisation code, then one region per frame
// (absent as the special code 0), and the confidence file with an empty first line.
void WriteVotTextResult(const fs::path& folder, const std::string& sequence, const JobResult& job) {
    std::string regions = "1\n", confidence = "\n";
    for (int i = 1; i < job.FrameCount(); ++i) {
        regions += job.boxes[i] ? FormatVotRectangle(job.boxes[i]) + "\n" : "0\n";
        std::ostringstream c;
        c.precision(17);
        c << job.confidence[i];
        confidence += c.str() + "\n";
    }
    testing::WriteText(folder / sequence / (sequence + "_001.txt"), regions);
    testing::WriteText(folder / sequence / (sequence + "_001_confidence.value"), confidence);
}

template <typename T>
void Put(std::string& bytes, T value) {
    char raw[sizeof(T)];
    std::memcpy(raw, &value, sizeof(T));
    bytes.append(raw, sizeof(T));
}

// The binary trajectory (vot/region/io.py write_trajectory_binary): "<hI" version 1 and the
// length, then "<BI" for a special code and "<Bffff" for a rectangle.
void WriteVotBinaryResult(const fs::path& folder, const std::string& sequence,
                          const JobResult& job) {
    std::string bytes;
    Put<std::int16_t>(bytes, 1);
    Put<std::uint32_t>(bytes, static_cast<std::uint32_t>(job.FrameCount()));
    Put<std::uint8_t>(bytes, 0);
    Put<std::uint32_t>(bytes, 1);
    std::string confidence = "\n";
    for (int i = 1; i < job.FrameCount(); ++i) {
        if (job.boxes[i]) {
            Put<std::uint8_t>(bytes, 1);
            for (double v : {job.boxes[i]->x, job.boxes[i]->y, job.boxes[i]->w, job.boxes[i]->h})
                Put<float>(bytes, static_cast<float>(v));
        } else {
            Put<std::uint8_t>(bytes, 0);
            Put<std::uint32_t>(bytes, 0);
        }
        confidence += std::to_string(job.confidence[i]) + "\n";
    }
    testing::WriteText(folder / sequence / (sequence + "_001.bin"), bytes);
    testing::WriteText(folder / sequence / (sequence + "_001_confidence.value"), confidence);
}

TEST_F(VotLayoutTest, EvalReadsVotResultFoldersAndScoresThemAsTheRun) {
    const fs::path run = Run("vot");
    const ResultStore store(run);
    const fs::path results = dir_.Path() / "vot_results";
    for (const char* sequence : {"alpha", "beta"}) {
        WriteVotTextResult(results / "TM" / "longterm", sequence,
                           *store.ReadJob(store.JobPath("TM", "vot", sequence)));
        WriteVotBinaryResult(results / "KCF" / "rgbd-unsupervised", sequence,
                             *store.ReadJob(store.JobPath("KCF", "vot", sequence)));
    }
    ResultFolderOptions options;
    options.ground_truth = dir_.Path() / "vot";
    options.results = results;
    options.profiles = kProfiles;
    const ExperimentEvaluation from_files = EvaluateResultFolders(options);
    const ExperimentEvaluation from_run = EvaluateRunFolder(run, kProfiles);
    ASSERT_EQ(from_files.profiles.size(), 3u);
    for (size_t p = 0; p < 3; ++p) {
        // Folders are sorted (KCF, TM); the run lists TM first.
        const auto& files = from_files.profiles[p].variants;
        const auto& ours = from_run.profiles[p].variants;
        ASSERT_EQ(files[1].variant, "TM");
        SCOPED_TRACE(from_files.profiles[p].profile.name);
        const auto& text = files[1].evaluation.overall;
        EXPECT_EQ(text.success_rate, ours[0].evaluation.overall.success_rate);
        EXPECT_EQ(text.auc, ours[0].evaluation.overall.auc);
        EXPECT_EQ(text.lt_f, ours[0].evaluation.overall.lt_f);
        // float32 boxes: equal to float precision.
        const auto& binary = files[0].evaluation.overall;
        EXPECT_NEAR(binary.auc, ours[1].evaluation.overall.auc, 1e-6);
        EXPECT_NEAR(binary.lt_f, ours[1].evaluation.overall.lt_f, 1e-6);
    }

    // Two experiments for one tracker: which one is asked.
    WriteVotTextResult(results / "TM" / "baseline", "alpha",
                       *store.ReadJob(store.JobPath("TM", "vot", "alpha")));
    EXPECT_THAT([&] { EvaluateResultFolders(options); },
                ThrowsMessage<Error>(HasSubstr("several VOT experiments (")));
    options.vot_experiment = "longterm";
    // KCF's results are in rgbd-unsupervised only.
    EXPECT_THAT([&] { EvaluateResultFolders(options); },
                ThrowsMessage<Error>(HasSubstr("no result for sequence 'alpha'")));
    fs::remove_all(results / "KCF");
    EXPECT_NO_THROW(EvaluateResultFolders(options));

    // A confidence file of another length, and a malformed region, name the file.
    const fs::path beta = results / "TM" / "longterm" / "beta";
    testing::WriteText(beta / "beta_001_confidence.value", "\n0.5\n");
    EXPECT_THAT(
        [&] { EvaluateResultFolders(options); },
        ThrowsMessage<Error>(HasSubstr("beta_001_confidence.value: 2 confidence values for a "
                                       "trajectory of 12 frames")));
    testing::WriteText(beta / "beta_001.txt", "1\n1,2,3\n");
    EXPECT_THAT([&] { EvaluateResultFolders(options); },
                ThrowsMessage<Error>(HasSubstr("beta_001.txt:2: 3 values")));
}

}  // namespace
}  // namespace rgbdbench::harness
