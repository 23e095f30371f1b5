// The config's "synthesize" key: render when missing or stale, reuse when current, never replace
// a folder that is not ours; and the CLI commands synth, show and convert.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "SynthFixture.h"
#include "TestData.h"
#include "harness/common/Error.h"
#include "harness/config/ExperimentConfig.h"
#include "harness/dataset/Dataset.h"
#include "harness/run/SynthesizedDataset.h"
#include "harness/synth/ContactSheet.h"

namespace rgbdbench::synth {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string FileText(const fs::path& file) {
    std::ifstream in(file);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// The CLI's exit code, its stdout and stderr appended to *output (defined below).
int RunCli(const std::string& arguments, std::string* output);

harness::DatasetConfig SmokeDataset(const fs::path& path, int seed) {
    const json document = {
        {"name", "t"},
        {"datasets",
         {{{"path", path.string()}, {"synthesize", {{"suite", "smoke"}, {"seed", seed}}}}}},
        {"trackers", {{{"plugin", "opencv"}, {"type", "csrt"}}}}};
    return harness::ParseExperimentConfig(document, "/cfg/x.json").datasets.at(0);
}

TEST(SynthCache, ReusesWhenCurrentRerendersWhenStaleNeverReplacesForeignFolders) {
    testing::TemporaryFolder tmp("synth-cache");
    const fs::path path = tmp.Path() / "cache" / "smoke";
    std::ostringstream log;
    // Current: the fixture's rendering (seed 1) is reused. (A missing folder is rendered: the
    // CLI test below.)
    fs::create_directories(path.parent_path());
    fs::copy(testing::SmokeSuiteDir(), path, fs::copy_options::recursive);
    EXPECT_TRUE(IsSuiteCurrent(path, "smoke", SynthParams{}));
    const auto written = fs::last_write_time(path / "synth.json");
    EXPECT_FALSE(harness::PrepareSynthesizedDataset(SmokeDataset(path, 1), log));
    EXPECT_EQ(fs::last_write_time(path / "synth.json"), written);
    EXPECT_EQ(harness::LoadDataset(SmokeDataset(path, 1).options).size(), 3u);

    // Another seed is stale: rendered again, and the stamp says so.
    EXPECT_TRUE(harness::PrepareSynthesizedDataset(SmokeDataset(path, 4), log));
    EXPECT_TRUE(IsSuiteCurrent(path, "smoke", [] {
        SynthParams p;
        p.seed = 4;
        return p;
    }()));
    EXPECT_FALSE(IsSuiteCurrent(path, "smoke", SynthParams{}));

    // An interrupted render (no stamp written) is not current.
    fs::remove(path / "synth.json");
    EXPECT_FALSE(IsSuiteCurrent(path, "smoke", [] {
        SynthParams p;
        p.seed = 4;
        return p;
    }()));
    // ...but a folder without stamp is not ours to delete.
    try {
        harness::PrepareSynthesizedDataset(SmokeDataset(path, 4), log);
        FAIL() << "replaced a folder without a stamp";
    } catch (const harness::Error& e) {
        EXPECT_NE(std::string(e.what()).find("datasets[0].synthesize"), std::string::npos)
            << e.what();
        EXPECT_NE(std::string(e.what()).find("refusing"), std::string::npos) << e.what();
    }
    EXPECT_TRUE(fs::exists(path / "smoke_turn" / "frames.json"));
    for (const auto& entry : fs::directory_iterator(path.parent_path()))
        EXPECT_EQ(entry.path().filename().string().find(".smoke.partial"), std::string::npos);
}

// Issue 14, case 1: rendering another seed into a folder deleted a user's folder inside it, and a
// run whose "synthesize" seed changed deleted results stored there.
TEST(SynthCache, ReRenderingNeverDeletesWhatARenderDidNotWrite) {
    testing::TemporaryFolder tmp("synth-foreign");
    const fs::path path = tmp.Path() / "smoke";
    fs::copy(testing::SmokeSuiteDir(), path, fs::copy_options::recursive);
    testing::WriteText(path / "mine" / "notes.txt", "keep");
    testing::WriteText(path / "smoke_turn" / "results" / "x.json", "{}");
    testing::WriteText(path / "smoke_turn" / "rgb" / "notes.txt", "keep");
    testing::WriteText(path / "README", "keep");
    std::string error;
    std::ostringstream log;
    try {
        harness::PrepareSynthesizedDataset(SmokeDataset(path, 2), log);
    } catch (const harness::Error& e) {
        error = e.what();
    }
    EXPECT_EQ(error, "/cfg/x.json: datasets[0].synthesize: " + path.string() +
                         ": holds files that rgbdbench synth did not write (README, mine/, "
                         "smoke_turn/results/, smoke_turn/rgb/notes.txt); rendering the suite "
                         "again would delete them: move them out, or render into another folder");
    EXPECT_EQ(FileText(path / "mine" / "notes.txt"), "keep");
    EXPECT_TRUE(IsSuiteCurrent(path, "smoke", SynthParams{}));  // untouched, seed 1 still

    // The CLI says the same and exits 2; once the foreign entries are gone it renders.
    std::string text;
    EXPECT_EQ(RunCli("synth --suite smoke --seed 2 --out " + path.string(), &text), 2) << text;
    EXPECT_NE(text.find("holds files that rgbdbench synth did not write (README, mine/"),
              std::string::npos)
        << text;
    for (const char* foreign : {"mine", "README", "smoke_turn/results", "smoke_turn/rgb/notes.txt"})
        fs::remove_all(path / foreign);
    EXPECT_TRUE(harness::PrepareSynthesizedDataset(SmokeDataset(path, 2), log));
}

// Issue 14: a killed render left its .partial-PID folder forever; the next render removes it.
TEST(SynthCache, ARenderRemovesTheTemporaryFoldersOfKilledRenders) {
    testing::TemporaryFolder tmp("synth-stale");
    const fs::path path = tmp.Path() / "smoke";
    fs::copy(testing::SmokeSuiteDir(), path, fs::copy_options::recursive);
    const fs::path stale = tmp.Path() / ".smoke.partial-999999999";
    testing::WriteText(stale / "smoke_turn" / "frames.json", "{}");
    const fs::path other = tmp.Path() / ".other.partial-999999999";  // another suite's: kept
    testing::WriteText(other / "x", "");
    std::ostringstream log;
    EXPECT_TRUE(harness::PrepareSynthesizedDataset(SmokeDataset(path, 3), log));
    EXPECT_FALSE(fs::exists(stale)) << log.str();
    EXPECT_TRUE(fs::exists(other));
    EXPECT_NE(log.str().find("removed " + stale.string() + ", left by an interrupted render"),
              std::string::npos)
        << log.str();
}

// `"exact_depth": true` in a config is `synth --exact-depth`: a Kinect-noise rendering of the
// same suite and seed is stale for it and rendered again, stamped with the exact sensor.
TEST(SynthCache, ExactDepthFromTheConfigRendersWithTheExactSensor) {
    testing::TemporaryFolder tmp("synth-exact");
    const fs::path path = tmp.Path() / "smoke";
    fs::copy(testing::SmokeSuiteDir(), path, fs::copy_options::recursive);
    const json document = {
        {"name", "t"},
        {"datasets",
         {{{"path", path.string()},
           {"synthesize", {{"suite", "smoke"}, {"seed", 1}, {"exact_depth", true}}}}}},
        {"trackers", {{{"plugin", "opencv"}, {"type", "csrt"}}}}};
    const harness::DatasetConfig dataset =
        harness::ParseExperimentConfig(document, "/cfg/x.json").datasets.at(0);
    ASSERT_TRUE(dataset.synthesize);
    EXPECT_TRUE(dataset.synthesize->exact_depth);
    std::ostringstream log;
    EXPECT_TRUE(harness::PrepareSynthesizedDataset(dataset, log)) << log.str();
    SynthParams exact;
    exact.depth = ExactDepthParams();
    EXPECT_TRUE(IsSuiteCurrent(path, "smoke", exact));
    EXPECT_FALSE(IsSuiteCurrent(path, "smoke", SynthParams{}));
    EXPECT_FALSE(harness::PrepareSynthesizedDataset(dataset, log));  // now current: reused
}

TEST(SynthCache, ConfigChecksTheSynthesizeEntry) {
    auto error = [](const json& synthesize) {
        const json document = {{"name", "t"},
                               {"datasets", {{{"path", "d"}, {"synthesize", synthesize}}}},
                               {"trackers", {{{"plugin", "opencv"}, {"type", "csrt"}}}}};
        try {
            harness::ParseExperimentConfig(document, "/cfg/x.json");
        } catch (const harness::Error& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    EXPECT_NE(
        error({{"suite", "huge"}})
            .find("datasets[0].synthesize.suite: 'huge' is not one of: default, brisk, uneven, smoke"),
        std::string::npos)
        << error({{"suite", "huge"}});
    EXPECT_NE(error({{"seed", -1}}).find("synthesize.seed"), std::string::npos);
    EXPECT_NE(error({{"seeds", 1}}).find("unknown key"), std::string::npos);
    EXPECT_NE(error({{"exact_depth", 1}}).find("datasets[0].synthesize.exact_depth"),
              std::string::npos)
        << error({{"exact_depth", 1}});
    EXPECT_EQ(error(json::object()), "");
    const json plain = {{"name", "t"},
                        {"datasets", {{{"path", "d"}}}},
                        {"trackers", {{{"plugin", "opencv"}, {"type", "csrt"}}}}};
    EXPECT_FALSE(harness::ParseExperimentConfig(plain, "/cfg/x.json").datasets[0].synthesize);
}

TEST(ContactSheet, TilesRgbBesideDepthWithTheBoxesDrawn) {
    harness::DatasetOptions options;
    options.path = testing::SmokeSuiteDir() / "smoke_turn";
    const auto sequences = harness::LoadDataset(options);
    ASSERT_EQ(sequences.size(), 1u);
    ContactSheetParams params;
    params.frames = 4;
    params.columns = 2;
    params.scale = 0.5;
    TrackerBoxes tracker{"shifted", {}};
    for (const auto& box : sequences[0].ground_truth) {
        metrics::MaybeBox b = box;
        if (b) b->x += 20;
        tracker.boxes.push_back(b);
    }
    const cv::Mat sheet = MakeContactSheet(sequences[0], {tracker}, params);
    // Tiles of 160x120 RGB + 160x120 depth, 2 x 2 with 4 px gaps, 24 px legend.
    EXPECT_EQ(sheet.cols, 2 * 320 + 4);
    EXPECT_EQ(sheet.rows, 24 + 2 * (120 + 4));
    cv::Mat green, red;
    cv::inRange(sheet, cv::Scalar(50, 200, 50), cv::Scalar(70, 240, 70), green);
    cv::inRange(sheet, cv::Scalar(30, 30, 230), cv::Scalar(50, 50, 250), red);
    EXPECT_GT(cv::countNonZero(green), 100);
    EXPECT_GT(cv::countNonZero(red), 100);
    params.frames = 0;
    EXPECT_THROW(MakeContactSheet(sequences[0], {}, params), harness::Error);
}

int RunCli(const std::string& arguments, std::string* output) {
    const std::string command = std::string(RGBDBENCH_CLI) + " " + arguments + " 2>&1";
    FILE* pipe = popen(command.c_str(), "r");
    char buffer[512];
    while (fgets(buffer, sizeof buffer, pipe)) *output += buffer;
    return WEXITSTATUS(pclose(pipe));
}

// Rendering through the CLI is what ctest's fixture does (synth.RenderSmokeSuite); here the CLI
// finds that rendering current, refuses an unknown suite and draws a contact sheet from it.
TEST(SynthCli, SynthSkipsACurrentSuiteAndShowWritesASheet) {
    testing::TemporaryFolder tmp("synth-cli");
    const fs::path out = tmp.Path() / "smoke";
    fs::copy(testing::SmokeSuiteDir(), out, fs::copy_options::recursive);
    std::string text;
    ASSERT_EQ(RunCli("synth --suite smoke --seed 1 --out " + out.string(), &text), 0) << text;
    EXPECT_NE(text.find("already holds suite 'smoke' (seed 1)"), std::string::npos) << text;
    text.clear();
    EXPECT_EQ(RunCli("synth --suite nope --out " + out.string(), &text), 2) << text;
    EXPECT_NE(text.find("unknown suite 'nope'"), std::string::npos) << text;
    text.clear();
    const fs::path sheet = tmp.Path() / "sheet.png";
    ASSERT_EQ(RunCli("show " + (out / "smoke_occlusion").string() +
                         " --frames 3 --columns 3 --out " + sheet.string(),
                     &text),
              0)
        << text;
    const cv::Mat image = cv::imread(sheet.string());
    EXPECT_EQ(image.cols, 3 * (2 * 160) + 2 * 4);
    text.clear();
    EXPECT_EQ(RunCli("show " + out.string() + " --out " + sheet.string(), &text), 2) << text;
    EXPECT_NE(text.find("expected one sequence, found"), std::string::npos) << text;
}

// The rendered suite written in VOT layout by `rgbdbench convert` gives the same scores, under
// every profile, as the suite itself: the same tracker run on both, the reports compared.
TEST(SynthCli, ConvertedToVotLayoutTheSuiteScoresTheSame) {
    testing::TemporaryFolder tmp("synth-vot");
    const fs::path vot = tmp.Path() / "smoke_vot";
    std::string text;
    ASSERT_EQ(
        RunCli("convert " + testing::SmokeSuiteDir().string() + " --out " + vot.string(), &text), 0)
        << text;
    EXPECT_TRUE(fs::is_regular_file(vot / "list.txt"));
    EXPECT_TRUE(fs::is_regular_file(vot / "smoke_occlusion" / "sequence"));
    EXPECT_EQ(
        RunCli("convert " + testing::SmokeSuiteDir().string() + " --out " + vot.string(), &text), 2)
        << text;  // never over an existing folder
    json scores[2];
    const fs::path datasets[2] = {testing::SmokeSuiteDir(), vot};
    for (int k = 0; k < 2; ++k) {
        const fs::path config = tmp.Path() / ("run" + std::to_string(k) + ".json");
        testing::WriteText(
            config, json{{"name", "layouts"},
                         {"datasets", {{{"path", datasets[k].string()}}}},
                         {"trackers", {{{"name", "KCF"}, {"plugin", "opencv"}, {"type", "kcf"}}}},
                         {"profiles", {"ptb", "vot_lt", "vot_lt_toolkit"}},
                         {"output", (tmp.Path() / ("out" + std::to_string(k))).string()}}
                        .dump());
        text.clear();
        ASSERT_EQ(RunCli("run " + config.string(), &text), 0) << text;
        std::ifstream in(tmp.Path() / ("out" + std::to_string(k)) / "report" / "evaluation.json");
        scores[k] = json::parse(in).at("profiles");
        for (json& profile : scores[k]) profile["trackers"]["KCF"].erase("fps");  // timing differs
    }
    ASSERT_EQ(scores[0].size(), 3u);
    EXPECT_GT(scores[0][2]["trackers"]["KCF"]["lt_f"].get<double>(), 0.3) << scores[0].dump(1);
    EXPECT_EQ(scores[0], scores[1]);
}

}  // namespace
}  // namespace rgbdbench::synth
