#include <gtest/gtest.h>

#include "TestData.h"
#include "harness/common/Error.h"
#include "harness/config/ExperimentConfig.h"

namespace rgbdbench::harness {
namespace {

using nlohmann::json;

std::string ParseError(const std::string& text) {
    try {
        ParseExperimentConfig(json::parse(text), "/cfg/x.json");
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

const char* kMinimal = R"({"name": "t", "datasets": [{"path": "data"}],
                           "trackers": [{"plugin": "opencv", "type": "csrt"}]})";

TEST(ExperimentConfig, DefaultsAndRelativePaths) {
    const ExperimentConfig c = ParseExperimentConfig(json::parse(kMinimal), "/cfg/x.json");
    EXPECT_EQ(c.name, "t");
    ASSERT_EQ(c.datasets.size(), 1u);
    EXPECT_EQ(c.datasets[0].options.path, "/cfg/data");  // relative to the config file
    EXPECT_EQ(c.datasets[0].name, "data");
    EXPECT_EQ(c.trackers[0].name, "opencv/csrt");
    EXPECT_EQ(c.profiles, (std::vector<std::string>{"ptb", "stc"}));
    EXPECT_EQ(c.output, "results/t");
    EXPECT_EQ(c.jobs, 1);
}

TEST(ExperimentConfig, FullDatasetEntry) {
    const ExperimentConfig c = ParseExperimentConfig(json::parse(R"({
        "name": "t", "output": "../out", "jobs": 2, "profiles": ["ptb"],
        "datasets": [{"path": "/d/bag1", "name": "bag", "layout": "ptb", "depth": "corrected",
                      "sequences": ["bag1"], "max_frames": 10, "categories": "cats.json",
                      "ground_truth": {"dir": "/r/DAL", "format": "x1y1x2y2", "note": "DAL"},
                      "intrinsics": {"fx": 500, "fy": 501, "cx": 320, "cy": 240}}],
        "trackers": [{"name": "A", "plugin": "p", "type": "t", "parameters": {"k": 1},
                      "sweep": {"s": [1, 2]}}]})"),
                                                     "/cfg/x.json");
    const DatasetOptions& o = c.datasets[0].options;
    EXPECT_EQ(c.output, "/out");
    EXPECT_EQ(o.layout, DatasetLayout::kPtb);
    EXPECT_EQ(o.depth, DepthSource::kCorrected);
    EXPECT_EQ(o.max_frames, 10);
    EXPECT_EQ(o.ground_truth_format, BoxFormat::kX1Y1X2Y2);
    EXPECT_EQ(o.categories_file, "/cfg/cats.json");
    ASSERT_TRUE(o.intrinsics.has_value());
    EXPECT_DOUBLE_EQ(o.intrinsics->fy, 501);
    EXPECT_EQ(c.trackers[0].sweep.at("s").size(), 2u);
}

TEST(ExperimentConfig, PathParametersAreRelativeToTheConfigFile) {
    const ExperimentConfig c =
        ParseExperimentConfig(json::parse(R"({"name": "t", "datasets": [{"path": "d"}],
        "trackers": [{"plugin": "p", "type": "t",
                      "parameters": {"color_names_path": "../data/w2crs.txt", "model_path": "",
                                     "padding_path_px": 3, "other": "../x"},
                      "sweep": {"table_path": ["/abs/t.txt", "rel/t.txt"]}}]})"),
                              "/cfg/sub/x.json");
    const auto& p = c.trackers[0].parameters;
    EXPECT_EQ(p.at("color_names_path"), "/cfg/data/w2crs.txt");
    EXPECT_EQ(p.at("model_path"), "");      // empty: no file
    EXPECT_EQ(p.at("padding_path_px"), 3);  // not a *_path key
    EXPECT_EQ(p.at("other"), "../x");       // untouched
    EXPECT_EQ(c.trackers[0].sweep.at("table_path")[0], "/abs/t.txt");
    EXPECT_EQ(c.trackers[0].sweep.at("table_path")[1], "/cfg/sub/rel/t.txt");
}

TEST(ExperimentConfig, ErrorsNameTheJsonPath) {
    EXPECT_NE(
        ParseError(
            R"({"name": "t", "datasets": [{"path": "d"}], "trackers": [{"plugin": "p", "type": "t"}], "colour": 1})")
            .find("/cfg/x.json: colour: unknown key"),
        std::string::npos);
    EXPECT_NE(
        ParseError(
            R"({"name": "t", "datasets": [{"path": "d", "maxframes": 3}], "trackers": [{"plugin": "p", "type": "t"}]})")
            .find("datasets[0].maxframes: unknown key"),
        std::string::npos);
    EXPECT_NE(
        ParseError(
            R"({"name": "t", "datasets": [{"path": "d"}], "trackers": [{"plugin": "p", "type": 3}]})")
            .find("trackers[0].type: expected a string, found integer"),
        std::string::npos);
    EXPECT_NE(
        ParseError(R"({"name": "t", "datasets": [{"path": "d"}], "trackers": [{"plugin": "p"}]})")
            .find("trackers[0]: missing required key 'type'"),
        std::string::npos);
    EXPECT_NE(
        ParseError(
            R"({"name": "t", "datasets": [{"path": "d", "depth": "fancy"}], "trackers": [{"plugin": "p", "type": "t"}]})")
            .find("datasets[0].depth: 'fancy' is not one of: auto, raw, corrected"),
        std::string::npos);
    EXPECT_NE(
        ParseError(
            R"({"name": "t", "datasets": [{"path": "d"}], "trackers": [{"plugin": "p", "type": "t"}], "profiles": ["nope"]})")
            .find("profiles[0]"),
        std::string::npos);
    EXPECT_NE(
        ParseError(R"({"name": "t", "datasets": [], "trackers": [{"plugin": "p", "type": "t"}]})")
            .find("datasets: expected a non-empty array"),
        std::string::npos);
    EXPECT_NE(
        ParseError(
            R"({"name": "t", "datasets": [{"path": "d"}], "trackers": [{"plugin": "p", "type": "t", "sweep": {"a": []}}]})")
            .find("trackers[0].sweep: a: expected a non-empty array"),
        std::string::npos);
    EXPECT_NE(
        ParseError(
            R"({"name": "t", "datasets": [{"path": "d"}], "trackers": [{"plugin": "p", "type": "t", "sweep": [{"nme": "x"}]}]})")
            .find("trackers[0].sweep[0].nme: unknown key"),
        std::string::npos);
    EXPECT_NE(
        ParseError(
            R"({"name": "t", "datasets": [{"path": "d"}], "trackers": [{"plugin": "p", "type": "t", "parameters": {"a": 1}, "sweep": [{"parameters": {"a": 2}}]}]})")
            .find("trackers[0].sweep[0].parameters: a: is both set in the entry's parameters and "
                  "in a sweep point"),
        std::string::npos);
    EXPECT_NE(
        ParseError(
            R"({"name": "t", "datasets": [{"path": "d"}], "trackers": [{"plugin": "p", "type": "t", "sweep": 3}]})")
            .find("trackers[0].sweep: expected an object"),
        std::string::npos);
    EXPECT_NE(
        ParseError(
            R"({"name": "t", "datasets": [{"path": "d"}], "trackers": [{"plugin": "p", "type": "t", "sweep": []}]})")
            .find("trackers[0].sweep: expected a non-empty array"),
        std::string::npos);
    EXPECT_NE(
        ParseError(
            R"({"name": "t", "jobs": 0, "datasets": [{"path": "d"}], "trackers": [{"plugin": "p", "type": "t"}]})")
            .find("jobs: must be >= 1"),
        std::string::npos);
    EXPECT_NE(ParseError(R"([1, 2])").find("expected an object, found array"), std::string::npos);
}

TEST(ExperimentConfig, MissingDatasetFolderIsReportedWithItsHint) {
    const ExperimentConfig c = ParseExperimentConfig(
        json::parse(R"({"name": "t", "datasets": [{"path": "/no/such", "hint": "get it from X"}],
                        "trackers": [{"plugin": "p", "type": "t"}]})"),
        "/cfg/x.json");
    try {
        CheckDatasetFolders(c.datasets[0]);
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find(
                      "datasets[0].path: dataset folder /no/such does not exist (get it from X)"),
                  std::string::npos)
            << e.what();
    }
}

TEST(ExperimentConfig, UnreadableFile) {
    EXPECT_THROW(ReadExperimentConfig("/no/such/config.json"), Error);
    testing::TemporaryFolder dir("cfg");
    testing::WriteText(dir.Path() / "bad.json", "{\"name\": ");
    try {
        ReadExperimentConfig(dir.Path() / "bad.json");
        FAIL();
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("bad.json: not valid JSON"), std::string::npos);
    }
}

}  // namespace
}  // namespace rgbdbench::harness
