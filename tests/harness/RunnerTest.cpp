#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "TestData.h"
#include "harness/common/Error.h"
#include "harness/config/ExperimentConfig.h"
#include "harness/eval/EvaluateRun.h"
#include "harness/results/PtbSubmission.h"
#include "harness/results/ResultStore.h"
#include "harness/run/ExperimentPlan.h"
#include "harness/run/ExperimentRunner.h"

namespace rgbdbench::harness {
namespace {

namespace fs = std::filesystem;
using testing::SyntheticSequenceSpec;
using testing::TemporaryFolder;

class RunnerTest : public ::testing::Test {
protected:
    void SetUp() override {
        SyntheticSequenceSpec a, b;
        a.name = "alpha";
        b.name = "beta";
        b.shift_x_px = -1;
        b.start_x = 90;
        testing::WritePtbSequence(dir_.Path() / "data", a);
        testing::WritePtbSequence(dir_.Path() / "data", b);
        testing::WriteText(dir_.Path() / "data" / "categories.json",
                           R"({"alpha": ["rigid", "slow"], "beta": ["rigid", "fast"]})");
    }

    ExperimentConfig Config(const std::string& trackers) {
        testing::WriteText(
            dir_.Path() / "exp.json",
            R"({"name": "e", "output": "out", "jobs": 2, "profiles": ["ptb", "vot_lt"],
                               "datasets": [{"path": "data"}], "trackers": [)" +
                trackers + "]}");
        return ReadExperimentConfig(dir_.Path() / "exp.json");
    }

    RunSummary Run(const ExperimentConfig& config, bool force = false) {
        RunOptions options;
        options.force = force;
        std::ostringstream log;
        return RunExperiment(config, registry_, options, log);
    }

    TemporaryFolder dir_{"runner"};
    PluginRegistry registry_{{RGBDBENCH_PLUGIN_DIR}};
};

const char* kTrackers = R"({"name": "TM", "plugin": "example", "type": "template_matcher"},
                           {"name": "KCF", "plugin": "opencv", "type": "kcf"})";

TEST_F(RunnerTest, RunsStoresSkipsAndRecomputes) {
    const ExperimentConfig config = Config(kTrackers);
    RunSummary first = Run(config);
    EXPECT_EQ(first.jobs_total, 4);
    EXPECT_EQ(first.jobs_run, 4);
    EXPECT_EQ(first.jobs_failed, 0) << (first.failures.empty() ? "" : first.failures[0]);
    const ResultStore store(dir_.Path() / "out");
    const auto job = store.ReadJob(store.JobPath("TM", "data", "alpha"));
    ASSERT_TRUE(job && job->ok);
    EXPECT_EQ(job->FrameCount(), 12);
    EXPECT_EQ(job->time_s.size(), 12u);
    EXPECT_EQ(job->parameters.at("search_radius_px"),
              nlohmann::json::parse(
                  registry_.Find("example")->FindTrackerType("template_matcher").default_parameters)
                  .at("search_radius_px"));

    RunSummary second = Run(config);
    EXPECT_EQ(second.jobs_skipped, 4);
    EXPECT_EQ(second.jobs_run, 0);

    // A half-written file (as left by a crash without atomic writes) is recomputed, not read.
    testing::WriteText(store.JobPath("KCF", "data", "beta"), "{\"format\": \"rgbdbench-job-res");
    RunSummary third = Run(config);
    EXPECT_EQ(third.jobs_run, 1);
    EXPECT_EQ(third.jobs_skipped, 3);

    // Another parameter value is another job.
    const ExperimentConfig changed = Config(
        R"({"name": "TM", "plugin": "example", "type": "template_matcher", "parameters": {"search_radius_px": 12}},
           {"name": "KCF", "plugin": "opencv", "type": "kcf"})");
    RunSummary fourth = Run(changed);
    EXPECT_EQ(fourth.jobs_run, 2);
    EXPECT_EQ(Run(changed, /*force=*/true).jobs_run, 4);
}

TEST_F(RunnerTest, EvaluatesAgainstTheRecordedGroundTruth) {
    Run(Config(kTrackers));
    const ExperimentEvaluation evaluation = EvaluateRunFolder(dir_.Path() / "out", {});
    ASSERT_EQ(evaluation.profiles.size(), 2u);
    EXPECT_EQ(evaluation.profiles[0].profile.name, "ptb");
    EXPECT_EQ(evaluation.categories, (std::vector<std::string>{"rigid", "slow", "fast"}));
    for (const VariantEvaluation& v : evaluation.profiles[0].variants) {
        EXPECT_EQ(v.jobs_done, 2);
        EXPECT_GT(v.fps, 0);
        // A textured square translating 1-2 px per frame is easy: every frame overlaps > 0.5.
        EXPECT_GT(v.evaluation.overall.success_rate, 0.9) << v.variant;
        EXPECT_EQ(v.evaluation.per_sequence.size(), 2u);
        EXPECT_EQ(v.evaluation.per_category.at("rigid").sequence_count, 2);
    }
}

TEST_F(RunnerTest, FailingJobsAreRecordedAndTheRestGoesOn) {
    const std::string failing = RGBDBENCH_MISBEHAVING_PLUGIN;
    const ExperimentConfig config = Config(
        R"({"name": "TM", "plugin": "example", "type": "template_matcher"},
           {"name": "Throws", "plugin": ")" +
        failing + R"(", "type": "throw_at_3"},
           {"name": "NaN", "plugin": ")" +
        failing + R"(", "type": "nan_box"})");
    const RunSummary summary = Run(config);
    EXPECT_EQ(summary.jobs_run, 6);
    EXPECT_EQ(summary.jobs_failed, 4);
    const ResultStore store(dir_.Path() / "out");
    const auto thrown = store.ReadJob(store.JobPath("Throws", "data", "alpha"));
    ASSERT_TRUE(thrown);
    EXPECT_FALSE(thrown->ok);
    EXPECT_NE(thrown->error.find("deliberate failure at frame index 3"), std::string::npos)
        << thrown->error;
    const auto nan = store.ReadJob(store.JobPath("NaN", "data", "alpha"));
    EXPECT_NE(nan->error.find("invalid box"), std::string::npos) << nan->error;

    const ExperimentEvaluation evaluation = EvaluateRunFolder(dir_.Path() / "out", {"ptb"});
    const auto& variants = evaluation.profiles[0].variants;
    EXPECT_EQ(variants[0].jobs_failed, 0);
    EXPECT_EQ(variants[1].jobs_failed, 2);
    EXPECT_EQ(variants[1].jobs_done, 0);
    // One dataset: no per-dataset scores, and no per-dataset failure counts either.
    EXPECT_TRUE(variants[1].per_dataset.empty());
    EXPECT_TRUE(variants[1].failed_per_dataset.empty());
    // Failed jobs run again next time (they may have failed for a passing reason).
    EXPECT_EQ(Run(config).jobs_run, 4);
}

TEST_F(RunnerTest, FailedJobsAreCountedPerDataset) {
    SyntheticSequenceSpec again;
    again.name = "alpha";
    testing::WritePtbSequence(dir_.Path() / "data2", again);
    testing::WriteText(dir_.Path() / "exp3.json",
                       R"({"name": "e3", "output": "out5", "profiles": ["ptb"],
                           "datasets": [{"path": "data"}, {"path": "data2"}],
                           "trackers": [{"name": "TM", "plugin": "example", "type": "template_matcher"},
                                        {"name": "Throws", "plugin": ")" +
                           std::string(RGBDBENCH_MISBEHAVING_PLUGIN) +
                           R"(", "type": "throw_at_3"}]})");
    EXPECT_EQ(Run(ReadExperimentConfig(dir_.Path() / "exp3.json")).jobs_failed, 3);
    const ExperimentEvaluation evaluation = EvaluateRunFolder(dir_.Path() / "out5", {"ptb"});
    const VariantEvaluation& tm = evaluation.profiles[0].variants[0];
    const VariantEvaluation& throws = evaluation.profiles[0].variants[1];
    EXPECT_EQ(tm.per_dataset.size(), 2u);
    EXPECT_TRUE(tm.failed_per_dataset.empty());
    EXPECT_TRUE(throws.per_dataset.empty());
    EXPECT_EQ(throws.failed_per_dataset, (std::map<std::string, int>{{"data", 2}, {"data2", 1}}));
}

TEST_F(RunnerTest, DatasetOverrideAndPtbSubmission) {
    const ExperimentConfig config =
        Config(R"({"name": "TM", "plugin": "example", "type": "template_matcher"})");
    TemporaryFolder other("other");
    SyntheticSequenceSpec c;
    c.name = "gamma";
    c.frames = 6;
    testing::WritePtbSequence(other.Path(), c);
    RunOptions options;
    options.dataset_overrides = {other.Path() / "gamma"};
    options.output = dir_.Path() / "out2";
    std::ostringstream log;
    const RunSummary summary = RunExperiment(config, registry_, options, log);
    EXPECT_EQ(summary.jobs_total, 1);
    EXPECT_EQ(WritePtbSubmissions(dir_.Path() / "out2", dir_.Path() / "sub"), 1);
    std::ifstream in(dir_.Path() / "sub" / "TM" / "gamma.txt");
    std::string first;
    std::getline(in, first);
    double box[4];
    testing::SquareBox(c, 0, box);
    EXPECT_EQ(first, FormatPtbSubmission({metrics::Box{box[0], box[1], box[2], box[3]}})
                         .substr(0, first.size()));
    EXPECT_EQ(FormatPtbSubmission({std::nullopt, metrics::Box{1, 2, 3, 4}}),
              "NaN,NaN,NaN,NaN\n1.000000,2.000000,4.000000,6.000000\n");
}

TEST_F(RunnerTest, TwoDatasetsWithTheSameSequenceNamesAreScoredAndSubmittedApart) {
    // The same suite twice (as when one suite is rendered at two seeds): another "alpha" that
    // moves the other way.
    SyntheticSequenceSpec again;
    again.name = "alpha";
    again.shift_x_px = -2;
    again.start_x = 100;
    testing::WritePtbSequence(dir_.Path() / "data2", again);
    testing::WriteText(dir_.Path() / "exp2.json",
                       R"({"name": "e2", "output": "out4", "profiles": ["ptb"],
                           "datasets": [{"path": "data2"}, {"path": "data"}],
                           "trackers": [{"name": "TM", "plugin": "example", "type": "template_matcher"}]})");
    EXPECT_EQ(Run(ReadExperimentConfig(dir_.Path() / "exp2.json")).jobs_run, 3);
    const ExperimentEvaluation evaluation = EvaluateRunFolder(dir_.Path() / "out4", {"ptb"});
    const auto& per_sequence = evaluation.profiles[0].variants[0].evaluation.per_sequence;
    std::set<std::string> names;
    for (const auto& [name, scores] : per_sequence) names.insert(name);
    EXPECT_EQ(names, (std::set<std::string>{"data/alpha", "data2/alpha", "beta"}));
    // Each dataset scored alone, in the config's order: data2's one sequence is its whole
    // score, data's two pool.
    EXPECT_EQ(evaluation.datasets, (std::vector<std::string>{"data2", "data"}));
    const VariantEvaluation& tm = evaluation.profiles[0].variants[0];
    ASSERT_EQ(tm.per_dataset.size(), 2u);
    const metrics::Scores& data2 = tm.per_dataset.at("data2");
    EXPECT_EQ(data2.sequence_count, 1);
    EXPECT_EQ(data2.frame_count, per_sequence.at("data2/alpha").frame_count);
    EXPECT_DOUBLE_EQ(data2.success_rate, per_sequence.at("data2/alpha").success_rate);
    EXPECT_DOUBLE_EQ(data2.average_overlap, per_sequence.at("data2/alpha").average_overlap);
    const metrics::Scores& data = tm.per_dataset.at("data");
    EXPECT_EQ(data.sequence_count, 2);
    EXPECT_EQ(data.frame_count,
              per_sequence.at("data/alpha").frame_count + per_sequence.at("beta").frame_count);
    EXPECT_EQ(data.frame_count + data2.frame_count, tm.evaluation.overall.frame_count);
    // One submission file each, not one overwriting the other.
    EXPECT_EQ(WritePtbSubmissions(dir_.Path() / "out4", dir_.Path() / "sub4"), 3);
    EXPECT_TRUE(fs::exists(dir_.Path() / "sub4" / "TM" / "data" / "alpha.txt"));
    EXPECT_TRUE(fs::exists(dir_.Path() / "sub4" / "TM" / "data2" / "alpha.txt"));
    EXPECT_TRUE(fs::exists(dir_.Path() / "sub4" / "TM" / "beta.txt"));
}

TEST_F(RunnerTest, ASubmissionLeavesNoFileFromAnEarlierReport) {
    Run(Config(R"({"name": "TM", "plugin": "example", "type": "template_matcher"})"));
    const fs::path sub = dir_.Path() / "sub5";
    testing::WriteText(sub / "TM" / "gone.txt", "1,2,3,4\n");    // a sequence no longer run
    testing::WriteText(sub / "Old" / "alpha.txt", "1,2,3,4\n");  // a variant no longer run
    testing::WriteText(sub / "README", "not ours\n");
    EXPECT_EQ(WritePtbSubmissions(dir_.Path() / "out", sub), 2);
    EXPECT_TRUE(fs::exists(sub / "TM" / "alpha.txt"));
    EXPECT_TRUE(fs::exists(sub / "TM" / "beta.txt"));
    EXPECT_FALSE(fs::exists(sub / "TM" / "gone.txt"));
    EXPECT_FALSE(fs::exists(sub / "Old"));
    EXPECT_TRUE(fs::exists(sub / "README"));
}

TEST_F(RunnerTest, TheConfigsPublishedTablesReachTheManifestForALaterReport) {
    const fs::path table = fs::path(RGBDBENCH_CONFIGS_DIR) / "published" / "otr_cvpr2019.json";
    testing::WriteText(dir_.Path() / "exp6.json",
                       R"({"name": "e6", "output": "out6", "profiles": ["ptb"],
                           "datasets": [{"path": "data"}], "published": [")" +
                           table.string() + R"(#ptb_table1"],
                           "trackers": [{"name": "TM", "plugin": "example", "type": "template_matcher"}]})");
    Run(ReadExperimentConfig(dir_.Path() / "exp6.json"));
    EXPECT_EQ(ResultStore(dir_.Path() / "out6").ReadManifest().published,
              std::vector<std::string>{table.string() + "#ptb_table1"});
}

TEST_F(RunnerTest, InitialBoxOutsideTheImageFailsTheJobWithAReason) {
    testing::WriteText(dir_.Path() / "data" / "alpha" / "init.txt", "500,20,30,30\n");
    const RunSummary summary =
        Run(Config(R"({"name": "TM", "plugin": "example", "type": "template_matcher"})"));
    ASSERT_EQ(summary.jobs_failed, 1);
    EXPECT_NE(summary.failures[0].find("alpha: initial box (500"), std::string::npos)
        << summary.failures[0];
    EXPECT_NE(summary.failures[0].find("outside the 160x120 image"), std::string::npos)
        << summary.failures[0];
}

TEST_F(RunnerTest, ShardsPartitionTheJobListAndMergeIntoTheSameResults) {
    const ExperimentConfig config = Config(kTrackers);
    std::set<int> positions;
    int total = 0;
    for (int k = 0; k < 3; ++k) {
        PlanOptions plan_options;
        plan_options.shard = Shard{k, 3};
        std::ostringstream log;
        const auto plan = PlanExperiment(config, registry_, plan_options, log);
        EXPECT_EQ(plan->total_jobs, 4);
        for (const PlannedJob& job : plan->jobs) {
            EXPECT_EQ(job.position % 3, k);
            EXPECT_TRUE(positions.insert(job.position).second) << "job in two shards";
        }
        total += static_cast<int>(plan->jobs.size());
        RunOptions options;
        options.shard = Shard{k, 3};
        options.output = dir_.Path() / "sharded";
        EXPECT_EQ(RunExperiment(config, registry_, options, log).jobs_failed, 0);
    }
    EXPECT_EQ(total, 4);
    EXPECT_EQ(positions.size(), 4u);
    RunOptions local;
    local.output = dir_.Path() / "local";
    std::ostringstream log;
    RunExperiment(config, registry_, local, log);
    const auto sharded = EvaluateRunFolder(dir_.Path() / "sharded", {"ptb"});
    const auto unsharded = EvaluateRunFolder(dir_.Path() / "local", {"ptb"});
    ASSERT_EQ(sharded.profiles[0].variants.size(), unsharded.profiles[0].variants.size());
    for (size_t v = 0; v < sharded.profiles[0].variants.size(); ++v) {
        const auto& a = sharded.profiles[0].variants[v];
        const auto& b = unsharded.profiles[0].variants[v];
        EXPECT_EQ(a.jobs_done, 2);
        EXPECT_DOUBLE_EQ(a.evaluation.overall.average_overlap, b.evaluation.overall.average_overlap)
            << a.variant;  // deterministic trackers: the same boxes either way
    }
    // Re-planning after the sharded run: everything is done.
    PlanOptions again;
    again.output = dir_.Path() / "sharded";
    EXPECT_EQ(PlanExperiment(config, registry_, again, log)->DoneCount(), 4);
}

TEST(Shard, ParsesKOverN) {
    const Shard shard = ParseShard("2/5");
    EXPECT_EQ(shard.index, 2);
    EXPECT_EQ(shard.count, 5);
    for (const char* bad : {"5/5", "-1/3", "1", "1/0", "a/b", "1/3x"})
        EXPECT_THROW(ParseShard(bad), Error) << bad;
}

TEST_F(RunnerTest, RunWithoutGroundTruthCannotBeScored) {
    TemporaryFolder other("nogt");
    SyntheticSequenceSpec c;
    c.write_ground_truth = false;
    c.frames = 4;
    testing::WritePtbSequence(other.Path(), c);
    RunOptions options;
    options.dataset_overrides = {other.Path()};
    options.output = dir_.Path() / "out3";
    std::ostringstream log;
    RunExperiment(Config(R"({"plugin": "example", "type": "template_matcher"})"), registry_,
                  options, log);
    try {
        EvaluateRunFolder(dir_.Path() / "out3", {});
        FAIL();
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("no sequence of this run has ground truth"),
                  std::string::npos);
    }
}

}  // namespace
}  // namespace rgbdbench::harness
