// Issue 14: inputs a new user or a security reviewer tries, each once silently wrong, a crash or
// a loss; now each is refused with one message naming the file, line or JSON path (exit 2), or
// reported as what it is. Cases 1 (re-rendering a suite) and 6 (category plots) live with their
// code: tests/harness/synth/SuiteCacheTest.cpp and tests/report/PlotTest.cpp.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "TestData.h"
#include "harness/common/Error.h"
#include "harness/common/JsonFile.h"
#include "harness/config/ExperimentConfig.h"
#include "harness/dataset/BoxFile.h"
#include "harness/dataset/Dataset.h"
#include "harness/eval/EvaluateRun.h"
#include "harness/results/BoxJson.h"
#include "harness/results/ResultStore.h"
#include "harness/run/ExperimentRunner.h"
#include "metrics/Evaluation.h"

namespace rgbdbench::harness {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

using Output = testing::CliOutput;

// The CLI run from `folder` (the current folder by default), stderr merged into the text.
Output Cli(const std::string& arguments, const fs::path& folder = {}) {
    return testing::RunCliCommand(arguments, true, folder);
}

bool Contains(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

std::string ReadText(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

std::string ErrorOf(const std::function<void()>& action) {
    try {
        action();
    } catch (const std::exception& e) {
        return e.what();
    }
    return "";
}

// Two PTB-layout sequences, alpha and beta, in <dir>/data, and a config <dir>/exp.json running
// the example plugin's template matcher ("TM") and OpenCV's MOSSE on them.
class HostileInput : public ::testing::Test {
protected:
    void SetUp() override {
        testing::SyntheticSequenceSpec a, b;
        a.name = "alpha";
        b.name = "beta";
        b.start_x = 90;
        b.shift_x_px = -1;
        testing::WritePtbSequence(dir_.Path() / "data", a);
        testing::WritePtbSequence(dir_.Path() / "data", b);
    }

    fs::path WriteConfig(const std::string& rest, const std::string& file = "exp.json") {
        testing::WriteText(dir_.Path() / file, "{" + rest + "}");
        return dir_.Path() / file;
    }

    fs::path DefaultConfig() {
        return WriteConfig(R"("name": "e", "output": "out", "profiles": ["ptb"],
            "datasets": [{"path": "data"}],
            "trackers": [{"name": "TM", "plugin": "example", "type": "template_matcher"},
                         {"name": "MOSSE", "plugin": "opencv", "type": "mosse"}])");
    }

    RunSummary Run(const fs::path& config) {
        RunOptions options;
        std::ostringstream log;
        return RunExperiment(ReadExperimentConfig(config), registry_, options, log);
    }

    testing::TemporaryFolder dir_{"hostile"};
    PluginRegistry registry_{{RGBDBENCH_PLUGIN_DIR}};
};

// Case 2: a result copied into another variant's slot was scored as that variant's.
TEST_F(HostileInput, AResultInAnotherVariantsSlotIsFailedNotScored) {
    ASSERT_EQ(Run(DefaultConfig()).jobs_failed, 0);
    const ResultStore store(dir_.Path() / "out");
    fs::copy_file(store.JobPath("TM", "data", "alpha"), store.JobPath("MOSSE", "data", "alpha"),
                  fs::copy_options::overwrite_existing);
    const ExperimentEvaluation evaluation = EvaluateRunFolder(dir_.Path() / "out", {});
    const VariantEvaluation& mosse = evaluation.profiles.at(0).variants.at(1);
    ASSERT_EQ(mosse.variant, "MOSSE");
    EXPECT_EQ(mosse.jobs_done, 1);
    ASSERT_EQ(mosse.jobs_failed, 1);
    EXPECT_EQ(mosse.failed_sequences.at(0), "alpha");
    EXPECT_TRUE(Contains(mosse.failure_reasons.at(0), "the stored result is of variant 'TM'"))
        << mosse.failure_reasons.at(0);

    // The same for a file of this variant from another sequence, and for an edited file.
    fs::copy_file(store.JobPath("TM", "data", "beta"), store.JobPath("TM", "data", "alpha"),
                  fs::copy_options::overwrite_existing);
    json edited = ReadJsonFile(store.JobPath("TM", "data", "beta"));
    edited["parameters"]["search_radius_px"] = 3;
    testing::WriteText(store.JobPath("TM", "data", "beta"), edited.dump());
    const VariantEvaluation tm =
        EvaluateRunFolder(dir_.Path() / "out", {}).profiles.at(0).variants.at(0);
    ASSERT_EQ(tm.jobs_failed, 2);
    EXPECT_TRUE(
        Contains(tm.failure_reasons.at(0), "sequence 'data/beta', this slot's is 'data/alpha'"))
        << tm.failure_reasons.at(0);
    EXPECT_TRUE(Contains(tm.failure_reasons.at(1), "other parameters")) << tm.failure_reasons.at(1);
}

// Case 3: the dataset's "ground_truth" lost to the sequence's own file, without a word.
TEST_F(HostileInput, TheDatasetsGroundTruthOverrideWinsOverTheSequencesOwnFile) {
    std::string shifted;
    for (int i = 0; i < 12; ++i) shifted += std::to_string(10 + i) + ",20,15,15\n";
    testing::WriteText(dir_.Path() / "reference" / "alpha.txt", shifted);
    testing::WriteText(dir_.Path() / "reference" / "beta.txt", shifted);
    DatasetOptions options;
    options.path = dir_.Path() / "data";
    options.ground_truth_dir = dir_.Path() / "reference";
    options.ground_truth_note = "a reference tracker";
    const std::vector<Sequence> sequences = LoadDataset(options);
    ASSERT_EQ(sequences.size(), 2u);
    EXPECT_EQ(sequences[0].ground_truth_file, dir_.Path() / "reference" / "alpha.txt");
    EXPECT_EQ(sequences[0].ground_truth_note, "a reference tracker");
    ASSERT_TRUE(sequences[0].ground_truth.at(3));
    EXPECT_EQ(sequences[0].ground_truth[3]->x, 13);
    // A sequence the override has no file for is an error, not a silent fallback.
    fs::remove(dir_.Path() / "reference" / "beta.txt");
    EXPECT_TRUE(Contains(ErrorOf([&] { LoadDataset(options); }),
                         "no ground truth file for sequence 'beta'"));
}

// Case 4: a folder without frames.json (PTB) or Depth/ (STC) was dropped silently.
TEST_F(HostileInput, FoldersThatAreNoSequenceAreNamedWithTheReason) {
    fs::create_directories(dir_.Path() / "data" / "gamma" / "rgb");
    fs::create_directories(dir_.Path() / "data" / "delta" / "RGB");
    fs::create_directories(dir_.Path() / "data" / ".hidden");
    const Output out = Cli("plan " + DefaultConfig().string());
    EXPECT_EQ(out.exit_code, 0) << out.text;
    EXPECT_TRUE(Contains(out.text,
                         "datasets[0]: skipped 2 folders that are no sequence: delta (has "
                         "RGB/ but no Depth/), gamma (has rgb/ but no frames.json)"))
        << out.text;
    EXPECT_TRUE(Contains(out.text, "4 of 4 jobs")) << out.text;
}

// Case 5: a relative "plugin" path was resolved against the current folder.
TEST_F(HostileInput, ARelativePluginPathIsResolvedAgainstTheConfigsFolder) {
    const fs::path library = fs::path(RGBDBENCH_PLUGIN_DIR) / "librgbdbench_example.so";
    ASSERT_TRUE(fs::exists(library));
    const fs::path config = WriteConfig(
        R"("name": "e", "output": "out", "datasets": [{"path": "data"}], "trackers": [{"plugin": ")" +
        fs::relative(library, dir_.Path()).string() + R"(", "type": "template_matcher"}])");
    fs::create_directories(dir_.Path() / "elsewhere");
    for (const fs::path& folder : {dir_.Path(), dir_.Path() / "elsewhere", fs::path("/")}) {
        const Output out = Cli("plan " + config.string(), folder);
        EXPECT_EQ(out.exit_code, 0) << "from " << folder << ": " << out.text;
    }
}

// Case 7: "name": ".." wrote the run into the current folder, "." into results/ itself.
TEST_F(HostileInput, AnExperimentNameMustBeOneSafeFolderName) {
    for (const std::string name : {"..", ".", "a/b", ""}) {
        const fs::path config =
            WriteConfig(R"("name": ")" + name + R"(", "datasets": [{"path": "data"}],
            "trackers": [{"plugin": "example", "type": "template_matcher"}])");
        const std::string error = ErrorOf([&] { ReadExperimentConfig(config); });
        EXPECT_TRUE(Contains(error, config.string() + ": name: ")) << name << ": " << error;
    }
    const fs::path dataset =
        WriteConfig(R"("name": "e", "datasets": [{"path": "data", "name": ".."}],
        "trackers": [{"plugin": "example", "type": "template_matcher"}])");
    EXPECT_TRUE(
        Contains(ErrorOf([&] { ReadExperimentConfig(dataset); }), "datasets[0].name: '..' is not"));
}

// Case 8: --opencv-threads 100000 segfaulted inside TBB at exit (139) after writing everything.
TEST_F(HostileInput, AnAbsurdOpenCvThreadCountIsRefusedWithItsRange) {
    const Output out = Cli("run " + DefaultConfig().string() + " --opencv-threads 100000");
    EXPECT_EQ(out.exit_code, 2) << out.text;
    EXPECT_TRUE(Contains(out.text, "--opencv-threads")) << out.text;
    EXPECT_TRUE(Contains(out.text, "not in range 1 to 256")) << out.text;
    EXPECT_FALSE(fs::exists(dir_.Path() / "out"));
}

// Case 9: a 300-character variant name passed, then every run failed on "File name too long".
TEST_F(HostileInput, NamesTooLongForAFileNameAreRefusedWhenTheConfigIsRead) {
    const std::string long_name(300, 'v');
    const fs::path config = WriteConfig(R"("name": "e", "datasets": [{"path": "data"}],
        "trackers": [{"name": ")" + long_name +
                                        R"(", "plugin": "example", "type": "template_matcher"}])");
    EXPECT_TRUE(Contains(ErrorOf([&] { ReadExperimentConfig(config); }),
                         "trackers[0].name: is 300 characters long"));
    // A grid's generated names are checked before any job runs.
    const fs::path grid =
        WriteConfig(R"("name": "e", "output": "out", "datasets": [{"path": "data"}],
        "trackers": [{"name": ")" +
                    std::string(190, 'g') + R"(", "plugin": "example",
                      "type": "template_matcher", "sweep": {"search_radius_px": [4, 8]}}])");
    const Output out = Cli("run " + grid.string());
    EXPECT_EQ(out.exit_code, 2) << out.text;
    EXPECT_TRUE(Contains(out.text, "trackers[0]: the variant name 'ggg")) << out.text;
    EXPECT_TRUE(Contains(out.text, "at most 200")) << out.text;
    EXPECT_FALSE(fs::exists(dir_.Path() / "out" / "jobs"));
}

// Case 10: coordinates of 1.7e308 gave NaN overlaps: average overlap n/a, vot_lt F 0 starred.
TEST_F(HostileInput, BoxesBeyondTheCoordinateRangeAreRefusedWhereverTheyComeFrom) {
    EXPECT_TRUE(
        Contains(ErrorOf([] { ReadBoxText("1,2,3,4\n1.7e308,0,1.7e308,10\n", {}, "gt.txt"); }),
                 "gt.txt:2: column 1 is 1.7e308, beyond the range of a box coordinate"));
    BoxFileOptions corners;
    corners.format = BoxFormat::kX1Y1X2Y2;
    EXPECT_THROW(ReadBoxText("-1e300,0,1e300,10\n", corners, "r.txt"), Error);
    EXPECT_TRUE(Contains(ErrorOf([] {
                             BoxesFromJson(json::parse("[[1,2,3,4],[1.7e308,0,1.7e308,1]]"),
                                           "r.json: frames.box");
                         }),
                         "r.json: frames.box[1]: "));
    // The metrics check their input too, whatever built it.
    metrics::TrackedSequence sequence{
        "s",
        {metrics::Box{0, 0, 10, 10}, metrics::Box{1.7e308, 0, 1.7e308, 10}},
        {metrics::Box{0, 0, 10, 10}, metrics::Box{1.7e308, 0, 1.7e308, 10}},
        {},
        {},
        {}};
    for (const char* profile : {"ptb", "vot_lt"}) {
        EXPECT_TRUE(Contains(ErrorOf([&] {
                                 metrics::EvaluateTracker(metrics::GetMetricProfile(profile),
                                                          {sequence});
                             }),
                             "sequence 's', frame 2: the ground-truth box has a coordinate beyond"))
            << profile;
    }
    // End to end: eval names the file and line, exit 2.
    testing::WriteText(dir_.Path() / "gt" / "alpha.txt", "1,2,3,4\n1.7e308,2,1.7e308,4\n");
    testing::WriteText(dir_.Path() / "res" / "T" / "alpha.txt", "1,2,3,4\n1,2,3,4\n");
    const Output out = Cli("eval --profile vot_lt --gt " + (dir_.Path() / "gt").string() +
                           " --results " + (dir_.Path() / "res").string());
    EXPECT_EQ(out.exit_code, 2) << out.text;
    EXPECT_TRUE(Contains(out.text, "alpha.txt:2: column 1 is 1.7e308")) << out.text;
}

// Weaker points of issue 14, each small.

TEST_F(HostileInput, CommandLineErrorsExit2WithAShortMessage) {
    const Output unknown = Cli("run " + DefaultConfig().string() + " --frobnicate");
    EXPECT_EQ(unknown.exit_code, 2) << unknown.text;
    const Output range = Cli("synth --suite smoke --out x --seed " + std::string(300, '9'));
    EXPECT_EQ(range.exit_code, 2) << range.text;
    EXPECT_TRUE(Contains(range.text, "(300 characters)")) << range.text;
    EXPECT_LT(range.text.size(), 300u) << range.text;
    // CLI11's own range check printed its bound, DBL_MAX, in 309 digits.
    const Output jobs = Cli("run " + DefaultConfig().string() + " -j 0");
    EXPECT_EQ(jobs.exit_code, 2) << jobs.text;
    EXPECT_TRUE(Contains(jobs.text, "expected an integer >= 1, found 0")) << jobs.text;
    EXPECT_LT(jobs.text.size(), 200u) << jobs.text;
    EXPECT_EQ(Cli("--help").exit_code, 0);
    EXPECT_EQ(Cli("--version").exit_code, 0);
}

TEST_F(HostileInput, DuplicateJsonKeysAreRefusedWithTheirPath) {
    const fs::path config = WriteConfig(R"("name": "e", "datasets": [{"path": "data"}],
        "trackers": [{"plugin": "example", "type": "template_matcher"},
                     {"plugin": "opencv", "type": "kcf", "parameters": {"lambda": 1, "lambda": 2}}])");
    EXPECT_EQ(ErrorOf([&] { ReadExperimentConfig(config); }),
              config.string() + ": trackers[1].parameters.lambda: the key is given twice in one "
                                "object (JSON readers disagree on which one counts; keep one)");
    const fs::path top = WriteConfig(R"("name": "e", "name": "f")");
    EXPECT_TRUE(Contains(ErrorOf([&] { ReadExperimentConfig(top); }),
                         top.string() + ": name: the key is given twice"));
    // Keys repeated in different objects are fine.
    EXPECT_NO_THROW(
        ParseJsonText(R"({"a": {"x": 1}, "b": {"x": 1}, "c": [{"x": 1}, {"x": 2}]})", "t"));
    EXPECT_TRUE(
        Contains(ErrorOf([] { ParseJsonText(R"({"c": [{"x": 1}, {"x": 2, "x": 3}]})", "t"); }),
                 "t: c[1].x: the key is given twice"));
}

TEST_F(HostileInput, AConfigPathThatIsAFolderSaysSo) {
    const Output out = Cli("run " + dir_.Path().string());
    EXPECT_EQ(out.exit_code, 2) << out.text;
    EXPECT_TRUE(Contains(
        out.text, "rgbdbench: error: " + dir_.Path().string() + ": is a folder, not a config"))
        << out.text;
}

TEST_F(HostileInput, AnIntegerParameterBeyond32BitsIsRefusedBeforeAnyJob) {
    const fs::path config =
        WriteConfig(R"("name": "e", "output": "out", "datasets": [{"path": "data"}],
        "trackers": [{"plugin": "example", "type": "template_matcher",
                      "parameters": {"search_radius_px": 2147483648}}])");
    const Output out = Cli("run " + config.string());
    EXPECT_EQ(out.exit_code, 2) << out.text;
    EXPECT_TRUE(Contains(out.text,
                         "trackers[0].parameters.search_radius_px: 2147483648 is outside the "
                         "range of an integer parameter"))
        << out.text;
    EXPECT_FALSE(fs::exists(dir_.Path() / "out" / "jobs"));
}

TEST_F(HostileInput, TheOutputFolderMayNotBeInsideADataset) {
    const Output out = Cli("run " + DefaultConfig().string() + " --out " +
                           (dir_.Path() / "data" / "alpha" / "r").string());
    EXPECT_EQ(out.exit_code, 2) << out.text;
    EXPECT_TRUE(Contains(out.text, "is inside the dataset folder")) << out.text;
    EXPECT_FALSE(fs::exists(dir_.Path() / "data" / "alpha" / "r"));
}

TEST_F(HostileInput, AFolderHoldingOnlySlurmLogsIsARunFolderToBe) {
    // scripts/slurm/submit.sh has Slurm create <results>/slurm/ for the shards' logs before any
    // shard writes the manifest; a shard must still run there.
    testing::WriteText(dir_.Path() / "sub" / "slurm" / "shard-1_0.out", "array.sbatch: shard 0/4");
    const Output out =
        Cli("run " + DefaultConfig().string() + " --out " + (dir_.Path() / "sub").string());
    EXPECT_EQ(out.exit_code, 0) << out.text;
    EXPECT_TRUE(fs::exists(dir_.Path() / "sub" / "manifest.json"));
    // A file named slurm is not that folder.
    testing::WriteText(dir_.Path() / "other" / "slurm", "x");
    EXPECT_EQ(Cli("run " + DefaultConfig().string() + " --out " + (dir_.Path() / "other").string())
                  .exit_code,
              2);
}

TEST_F(HostileInput, AFolderThatIsNoRunFolderIsNotWrittenInto) {
    testing::WriteText(dir_.Path() / "mine" / "report" / "index.html", "my page");
    const Output out =
        Cli("run " + DefaultConfig().string() + " --out " + (dir_.Path() / "mine").string());
    EXPECT_EQ(out.exit_code, 2) << out.text;
    EXPECT_TRUE(Contains(out.text, "is not a run folder (no manifest.json) and not empty (report)"))
        << out.text;
    EXPECT_EQ(ReadText(dir_.Path() / "mine" / "report" / "index.html"), "my page");
    EXPECT_FALSE(fs::exists(dir_.Path() / "mine" / "jobs"));
    // `report --out` into a folder that holds no report either.
    ASSERT_EQ(Cli("run " + DefaultConfig().string()).exit_code, 0);
    const Output report = Cli("report " + (dir_.Path() / "out").string() + " --out " +
                              (dir_.Path() / "mine" / "report").string());
    EXPECT_EQ(report.exit_code, 2) << report.text;
    EXPECT_EQ(ReadText(dir_.Path() / "mine" / "report" / "index.html"), "my page");
    // An earlier report is ours to replace.
    EXPECT_EQ(Cli("report " + (dir_.Path() / "out").string()).exit_code, 0);
}

TEST_F(HostileInput, FrameTimeoutMustBeAFiniteNumber) {
    for (const char* value : {"nan", "inf", "-1", "3x"}) {
        const Output out =
            Cli("run " + DefaultConfig().string() + " --isolate --frame-timeout " + value);
        EXPECT_EQ(out.exit_code, 2) << value << ": " << out.text;
        EXPECT_TRUE(Contains(out.text, "expected a finite number >= 0")) << out.text;
    }
}

TEST_F(HostileInput, EvalOptionsForResultFoldersAreRefusedWithoutGt) {
    ASSERT_EQ(Run(DefaultConfig()).jobs_failed, 0);
    for (const std::string option :
         {"--gt-note reference", "--result-format xywh", "--gt-format x1y1x2y2"}) {
        const Output out = Cli("eval --results " + (dir_.Path() / "out").string() + " " + option);
        EXPECT_EQ(out.exit_code, 2) << option << ": " << out.text;
        EXPECT_TRUE(Contains(out.text, "applies to result folders scored with --gt only"))
            << out.text;
    }
}

// Released results as x1,y1,x2,y2 read as x,y,w,h scored AUC 0.087 without a hint; the reverse
// failed on "negative box size" without naming --result-format.
TEST_F(HostileInput, EvalSaysWhenTheBoxFormatLooksWrong) {
    std::string gt, corners;
    for (int i = 0; i < 10; ++i) {
        const int x = 100 + 3 * i, y = 80 + i;
        gt += std::to_string(x) + "," + std::to_string(y) + ",40,30\n";
        corners += std::to_string(x + 1) + "," + std::to_string(y) + "," + std::to_string(x + 41) +
                   "," + std::to_string(y + 30) + "\n";
    }
    testing::WriteText(dir_.Path() / "gt" / "s.txt", gt);
    testing::WriteText(dir_.Path() / "res" / "Corners" / "s.txt", corners);
    const std::string eval = "eval --gt " + (dir_.Path() / "gt").string() + " --results " +
                             (dir_.Path() / "res").string();
    const Output wrong = Cli(eval + " --profile stc");
    EXPECT_EQ(wrong.exit_code, 0) << wrong.text;
    EXPECT_TRUE(Contains(wrong.text,
                         "Corners: its boxes were read as xywh but fit the ground truth far "
                         "better as x1y1x2y2"))
        << wrong.text;
    EXPECT_TRUE(Contains(wrong.text, "give --result-format x1y1x2y2")) << wrong.text;
    const Output right = Cli(eval + " --profile stc --result-format x1y1x2y2");
    EXPECT_EQ(right.exit_code, 0) << right.text;
    EXPECT_FALSE(Contains(right.text, "its boxes were read as")) << right.text;

    testing::WriteText(dir_.Path() / "res" / "Corners" / "s.txt", gt);  // x,y,w,h now
    const Output reverse = Cli(eval + " --profile ptb");  // ptb reads x1,y1,x2,y2 by default
    EXPECT_EQ(reverse.exit_code, 2) << reverse.text;
    EXPECT_TRUE(Contains(reverse.text, "negative box size")) << reverse.text;
    EXPECT_TRUE(Contains(reverse.text, "read as x1,y1,x2,y2, the default of profile ptb; "
                                       "--result-format xywh reads them the other way"))
        << reverse.text;
}

TEST_F(HostileInput, TwoResultFilesForOneSequenceAreRefused) {
    testing::WriteText(dir_.Path() / "gt" / "s.txt", "1,2,3,4\n1,2,3,4\n");
    testing::WriteText(dir_.Path() / "res" / "OTR" / "s.txt", "1,2,3,4\n1,2,3,4\n");
    testing::WriteText(dir_.Path() / "res" / "OTR" / "OTR_s.txt", "9,9,3,4\n9,9,3,4\n");
    const Output out = Cli("eval --profile stc --gt " + (dir_.Path() / "gt").string() +
                           " --results " + (dir_.Path() / "res").string());
    EXPECT_EQ(out.exit_code, 2) << out.text;
    EXPECT_TRUE(Contains(out.text, "holds OTR_s.txt and s.txt for sequence 's'")) << out.text;
}

TEST_F(HostileInput, AHugeSweepIsRefusedBeforeItIsExpanded) {
    std::string values;
    for (int i = 0; i < 1000; ++i) values += (i ? "," : "") + std::to_string(i + 1);
    const fs::path config = WriteConfig(R"("name": "e", "datasets": [{"path": "data"}],
        "trackers": [{"plugin": "opencv", "type": "kcf",
                      "sweep": {"max_patch_size": [)" +
                                        values + R"(], "compressed_size": [)" + values + "]}}]");
    EXPECT_EQ(ErrorOf([&] { ReadExperimentConfig(config); }),
              config.string() +
                  ": trackers[0].sweep: the config declares more than 10000 tracker "
                  "variants (1000 x 1000 in this entry's grid); that is the limit per "
                  "config: split the sweep over several configs");
}

}  // namespace
}  // namespace rgbdbench::harness
