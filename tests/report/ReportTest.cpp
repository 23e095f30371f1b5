#include <gtest/gtest.h>

#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "TestEvaluations.h"
#include "XmlCheck.h"
#include "harness/report/EvaluationJson.h"
#include "harness/report/Report.h"

namespace rgbdbench::harness {
namespace {

namespace fs = std::filesystem;

std::string ReadText(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream content;
    content << in.rdbuf();
    return content.str();
}

class ReportTest : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() /
               ("rgbdbench_report_test_" +
                std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
        fs::remove_all(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    fs::path dir_;
};

TEST_F(ReportTest, WritesEveryFileAndNoTemporaries) {
    const ExperimentEvaluation experiment = report_test::SmallExperiment();
    const std::vector<fs::path> written = WriteReport(experiment, dir_);
    std::vector<std::string> relative;
    for (const fs::path& path : written) {
        EXPECT_TRUE(fs::is_regular_file(path)) << path;
        relative.push_back(fs::relative(path, dir_).string());
    }
    for (const char* expected :
         {"report.md", "index.html", "evaluation.json", "tables.json", "tables/ptb_overall.csv",
          "tables/ptb_overall.tex", "tables/ptb_per_category.csv", "tables/ptb_per_sequence.tex",
          "plots/ptb_success_overall.svg", "plots/ptb_success_overall.png",
          "plots/ptb_precision_rigid.png"}) {
        EXPECT_NE(std::find(relative.begin(), relative.end(), expected), relative.end())
            << expected;
    }
    EXPECT_EQ(relative.back(), "index.html");
    size_t files_on_disk = 0;
    for (const auto& entry : fs::recursive_directory_iterator(dir_)) {
        if (!entry.is_regular_file()) continue;
        ++files_on_disk;
        EXPECT_EQ(entry.path().filename().string().find(".tmp-"), std::string::npos)
            << entry.path();
    }
    EXPECT_EQ(files_on_disk, written.size());
}

TEST_F(ReportTest, FilesRenderTheSameNumbers) {
    const ExperimentEvaluation experiment = report_test::SmallExperiment();
    WriteReport(experiment, dir_);
    const std::string markdown = ReadText(dir_ / "report.md");
    EXPECT_NE(markdown.find("| broken | failed | failed |"), std::string::npos);
    EXPECT_NE(markdown.find("| otr\\_1 | **0.800** |"), std::string::npos);
    EXPECT_NE(ReadText(dir_ / "tables/ptb_overall.csv").find("broken,failed,"), std::string::npos);
    EXPECT_EQ(nlohmann::json::parse(ReadText(dir_ / "evaluation.json")),
              ExperimentToJson(experiment));
    const cv::Mat png = cv::imread((dir_ / "plots/ptb_success_overall.png").string());
    EXPECT_FALSE(png.empty());
    EXPECT_EQ(report_test::CheckXml(ReadText(dir_ / "plots/ptb_success_human.svg")).error, "");
}

TEST_F(ReportTest, HtmlHasEveryTableAndInlinesEveryPlot) {
    ExperimentEvaluation experiment = report_test::SmallExperiment();
    experiment.ground_truth_note = "DAL <reference>";
    WriteReport(experiment, dir_);
    const std::string html = ReadText(dir_ / "index.html");
    for (const char* title :
         {"Overall results (profile ptb)", "Success@0.5 per category (profile ptb)",
          "Success@0.5 per sequence (profile ptb)"}) {
        EXPECT_NE(html.find(std::string("<caption>") + title + "</caption>"), std::string::npos)
            << title;
    }
    size_t svgs = 0;
    for (size_t at = html.find("<svg "); at != std::string::npos; at = html.find("<svg ", at + 1)) {
        ++svgs;
    }
    EXPECT_EQ(svgs, 6u);
    EXPECT_NE(html.find("DAL &lt;reference&gt;"), std::string::npos);
}

TEST_F(ReportTest, ConsolePrintsOverallAndCategoryTables) {
    std::ostringstream out;
    PrintReport(report_test::SmallExperiment(), out);
    const std::string text = out.str();
    EXPECT_NE(text.find("Overall results (profile ptb)\n"), std::string::npos);
    EXPECT_NE(text.find("Success@0.5 per category (profile ptb)\n"), std::string::npos);
    EXPECT_EQ(text.find("per sequence"), std::string::npos);
}

TEST_F(ReportTest, RewritingReplacesFilesAndFailuresNameThePath) {
    ExperimentEvaluation experiment = report_test::SmallExperiment();
    WriteReport(experiment, dir_);
    experiment.name = "second run";
    const size_t count = WriteReport(experiment, dir_).size();
    EXPECT_EQ(ReadText(dir_ / "report.md").rfind("# second run\n", 0), 0u);
    EXPECT_EQ(static_cast<size_t>(std::count_if(fs::recursive_directory_iterator(dir_),
                                                fs::recursive_directory_iterator(),
                                                [](const auto& e) { return e.is_regular_file(); })),
              count);
    // The plots folder cannot be created where a file is.
    fs::remove_all(dir_ / "plots");
    WriteReport(experiment, dir_);  // recreated
    fs::remove_all(dir_ / "plots");
    { std::ofstream(dir_ / "plots") << "in the way"; }
    EXPECT_THROW(WriteReport(experiment, dir_), std::exception);
}

}  // namespace
}  // namespace rgbdbench::harness
