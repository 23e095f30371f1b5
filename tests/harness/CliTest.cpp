// The CLI as a user runs it: the STC golden numbers, one-line errors, the plugin list.
#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <set>

#include "TestData.h"

namespace rgbdbench::harness {
namespace {

namespace fs = std::filesystem;

using Output = testing::CliOutput;

Output Cli(const std::string& arguments, bool merge_stderr = true) {
    return testing::RunCliCommand(arguments, merge_stderr);
}

// The OTR paper's STC table (AUC) and the folder names of the released results.
TEST(Cli, EvalReproducesThePapersStcAucColumn) {
    const fs::path data = testing::RepositoryDataDir();
    const Output out = Cli("eval --profile stc --gt " + (data / "stc" / "gt").string() +
                               " --results " + (data / "stc" / "results").string() + " --json",
                           false);
    ASSERT_EQ(out.exit_code, 0) << out.text;
    const auto json = nlohmann::json::parse(out.text);
    EXPECT_EQ(json.at("profile"), "stc");
    const std::vector<std::pair<std::string, double>> paper = {
        {"OTR", 0.49},    {"CSR_DCF", 0.45}, {"CADMS", 0.43},  {"STC", 0.40},
        {"DSKCF2", 0.39}, {"PT", 0.35},      {"DSKCF1", 0.34}, {"OAPF", 0.26}};
    for (const auto& [tracker, auc] : paper) {
        const double ours = json.at("trackers").at(tracker).at("auc").get<double>();
        // docs/metrics.md: the released OAPF results give 0.249, 0.011 below the printed 0.26; every
        // other tracker is within 0.01 of the paper.
        EXPECT_NEAR(ours, auc, tracker == "OAPF" ? 0.0115 : 0.01) << tracker;
    }
    EXPECT_NEAR(json.at("trackers").at("OTR").at("precision20").get<double>(), 0.589, 0.001);
}

TEST(Cli, PrintsTheTableForHumans) {
    const fs::path data = testing::RepositoryDataDir();
    const Output out = Cli("eval --profile stc --gt " + (data / "stc" / "gt").string() +
                           " --results " + (data / "stc" / "results").string());
    ASSERT_EQ(out.exit_code, 0) << out.text;
    EXPECT_NE(out.text.find("OTR"), std::string::npos);
    EXPECT_NE(out.text.find("0.494"), std::string::npos) << out.text;
}

// DAL and DIMP agree on bag1 at mean IoU 0.92 (both x1,y1,x2,y2 files; the shared data's README).
TEST(Cli, EvalWithAReferenceTrackerAsGroundTruth) {
    const fs::path data = testing::SharedDataDir();
    if (data.empty() || !fs::is_directory(data / "ptb" / "results" / "DAL"))
        GTEST_SKIP() << "../shared/data/ptb/results not present";
    const Output out =
        Cli("eval --profile ptb --gt " + (data / "ptb" / "results" / "DAL").string() +
                " --gt-format x1y1x2y2 --gt-note reference --results " +
                (data / "ptb" / "results").string() + " --json",
            false);
    ASSERT_EQ(out.exit_code, 0) << out.text;
    const auto json = nlohmann::json::parse(out.text);
    EXPECT_NEAR(json.at("trackers").at("DIMP").at("average_overlap").get<double>(), 0.92, 0.005);
    EXPECT_DOUBLE_EQ(json.at("trackers").at("DAL").at("average_overlap").get<double>(), 1.0);
}

// One version, from project(VERSION): what --version prints (never "unknown").
TEST(Cli, VersionIsTheProjectVersion) {
    const Output out = Cli("--version", false);
    EXPECT_EQ(out.exit_code, 0);
    EXPECT_EQ(out.text, std::string(RGBDBENCH_PROJECT_VERSION) + "\n");
}

TEST(Cli, BadConfigIsOneClearLine) {
    testing::TemporaryFolder dir("cli");
    testing::WriteText(
        dir.Path() / "c.json",
        R"({"name": "x", "datasets": [{"path": "."}], "trackers": [{"plugin": "opencv", "type": "csrt", "parameters": {"paddin": 2}}]})");
    const Output out = Cli("run " + (dir.Path() / "c.json").string());
    EXPECT_EQ(out.exit_code, 2);
    EXPECT_NE(out.text.find("rgbdbench: error: " + (dir.Path() / "c.json").string() +
                            ": trackers[0].parameters.paddin: unknown parameter of opencv/csrt"),
              std::string::npos)
        << out.text;
    EXPECT_EQ(std::count(out.text.begin(), out.text.end(), '\n'), 1) << out.text;
}

TEST(Cli, MissingDatasetSaysWhatItNeeds) {
    testing::TemporaryFolder dir("cli");
    testing::WriteText(
        dir.Path() / "c.json",
        R"({"name": "x", "datasets": [{"path": "nowhere", "hint": "put PTB there"}], "trackers": [{"plugin": "opencv", "type": "kcf"}]})");
    const Output out = Cli("run " + (dir.Path() / "c.json").string());
    EXPECT_EQ(out.exit_code, 2);
    EXPECT_NE(out.text.find("does not exist (put PTB there)"), std::string::npos) << out.text;
}

TEST(Cli, PluginsListsTrackerTypesAndDefaults) {
    const Output out = Cli("plugins --json", false);
    ASSERT_EQ(out.exit_code, 0) << out.text;
    const auto json = nlohmann::json::parse(out.text);
    std::set<std::string> names;
    for (const auto& plugin : json.at("plugins"))
        names.insert(plugin.at("plugin").get<std::string>());
    EXPECT_TRUE(names.count("opencv"));
    EXPECT_TRUE(names.count("example"));
}

TEST(Cli, UnknownSubcommandFails) { EXPECT_NE(Cli("frobnicate").exit_code, 0); }

}  // namespace
}  // namespace rgbdbench::harness
