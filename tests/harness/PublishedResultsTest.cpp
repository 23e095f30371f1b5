// The published numbers shipped in configs/published/ and the way they join a report: the
// transcription of the paper is checked against itself (ranks against values, mean ranks against
// the printed Avg. Rank), and bad files are errors naming the JSON path.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "TestData.h"
#include "harness/common/Error.h"
#include "harness/config/ExperimentConfig.h"
#include "harness/eval/EvaluateRun.h"
#include "harness/eval/PublishedResults.h"
#include "harness/report/TableBuilders.h"

namespace rgbdbench::harness {
namespace {

namespace fs = std::filesystem;

const fs::path kPaperFile = fs::path(RGBDBENCH_CONFIGS_DIR) / "published" / "otr_cvpr2019.json";

std::string ErrorOf(const std::string& document) {
    testing::TemporaryFolder dir("published");
    testing::WriteText(dir.Path() / "p.json", document);
    try {
        ReadPublishedTables(dir.Path() / "p.json");
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

TEST(PublishedResults, PaperTable1IsTranscribedConsistently) {
    const PublishedTable t = ReadPublishedTable({kPaperFile, "ptb_table1"});
    EXPECT_EQ(t.profile, "ptb");
    ASSERT_EQ(t.categories.size(), 11u);
    ASSERT_EQ(t.rows.size(), 13u);
    for (const PublishedRow& row : t.rows) {
        ASSERT_EQ(row.per_category.size(), 11u) << row.tracker;
        ASSERT_EQ(row.per_category_rank.size(), 11u) << row.tracker;
        // docs/metrics.md: Avg. Rank is the mean of the 11 category ranks (OTR: 26/11 = 2.36).
        double sum = 0;
        for (const auto& [category, rank] : row.per_category_rank) sum += rank;
        ASSERT_TRUE(row.average_rank.has_value()) << row.tracker;
        EXPECT_NEAR(sum / 11, *row.average_rank, 0.005) << row.tracker;
    }
    // In each category the printed ranks are 1..13, and a better rank never has a lower score
    // (equal two-decimal scores may rank either way: the server ranked unrounded numbers).
    for (const std::string& category : t.categories) {
        std::set<int> ranks;
        for (const PublishedRow& a : t.rows) {
            ranks.insert(a.per_category_rank.at(category));
            for (const PublishedRow& b : t.rows) {
                if (a.per_category_rank.at(category) < b.per_category_rank.at(category)) {
                    EXPECT_GE(a.per_category.at(category), b.per_category.at(category))
                        << category << ": " << a.tracker << " vs " << b.tracker;
                }
            }
        }
        EXPECT_EQ(ranks.size(), 13u) << category;
    }
    EXPECT_DOUBLE_EQ(*t.rows.front().overall, 0.769);
}

TEST(PublishedResults, PaperTablesTwoAndThree) {
    const PublishedTable stc = ReadPublishedTable({kPaperFile, "stc_table2"});
    EXPECT_EQ(stc.profile, "stc");
    EXPECT_EQ(stc.score, PublishedScore::kAuc);
    EXPECT_EQ(stc.categories, (std::vector<std::string>{"IV", "DV", "SV", "CDV", "DDV", "SDC",
                                                        "SCC", "BCC", "BSC", "PO"}));
    std::map<std::string, double> auc;
    for (const PublishedRow& row : stc.rows) auc[row.tracker] = *row.overall;
    EXPECT_EQ(auc, (std::map<std::string, double>{{"OTR", 0.49},
                                                  {"CSR-rgbd++", 0.45},
                                                  {"ca3dms+toh", 0.43},
                                                  {"STC", 0.40},
                                                  {"DS-KCF-Shape", 0.39},
                                                  {"PT", 0.35},
                                                  {"DS-KCF", 0.34},
                                                  {"OAPF", 0.26}}));
    const PublishedTable ablation = ReadPublishedTable({kPaperFile, "ptb_table3_ablation"});
    ASSERT_EQ(ablation.rows.size(), 3u);
    EXPECT_EQ(ablation.rows[1].tracker, "OTR-VS");
    EXPECT_DOUBLE_EQ(*ablation.rows[1].overall, 0.743);
    // Table 3's OTR row is Table 1's.
    const PublishedTable t1 = ReadPublishedTable({kPaperFile, "ptb_table1"});
    EXPECT_EQ(ablation.rows[0].per_category, t1.rows[0].per_category);
}

TEST(PublishedResults, ReferencesAndBadFilesNameWhatIsWrong) {
    EXPECT_THROW(ParsePublishedReference("configs/published/otr_cvpr2019.json"), Error);
    const PublishedReference r = ParsePublishedReference("a/b.json#t1");
    EXPECT_EQ(r.file, "a/b.json");
    EXPECT_EQ(r.table, "t1");
    try {
        ReadPublishedTable({kPaperFile, "table9"});
        FAIL();
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("no table 'table9' (tables: ptb_table1, stc_table2, "
                                             "ptb_table3_ablation)"),
                  std::string::npos)
            << e.what();
    }
    const std::string head = R"({"format": "rgbdbench-published/1", "source": "s", "tables": [
        {"id": "t", "caption": "c", "profile": "ptb", "score": "success_rate", "data": "d",
         "categories": ["a", "b"], "rows": [)";
    EXPECT_EQ(ErrorOf(head + R"({"tracker": "X", "overall": 0.5, "scores": [0.1, 0.2]}]}]})"), "");
    EXPECT_NE(ErrorOf(head + R"({"tracker": "X", "overall": 76.9}]}]})")
                  .find("tables[0].rows[0].overall: 76.9 is not a score in [0, 1]"),
              std::string::npos);
    EXPECT_NE(
        ErrorOf(head + R"({"tracker": "X", "scores": [0.1]}]}]})")
            .find("tables[0].rows[0].scores: expected an array of 2 values, one per category"),
        std::string::npos);
    EXPECT_NE(ErrorOf(head + R"({"tracker": "X", "scores": [0.1, "0.2"]}]}]})")
                  .find("tables[0].rows[0].scores[1]: expected a number or null, found string"),
              std::string::npos);
    EXPECT_NE(ErrorOf(head + R"({"tracker": "X"}, {"tracker": "X"}]}]})")
                  .find("tables[0].rows[1].tracker: 'X' appears twice"),
              std::string::npos);
    EXPECT_NE(ErrorOf(head + R"({"tracker": "X", "colour": 1}]}]})")
                  .find("tables[0].rows[0].colour: unknown key"),
              std::string::npos);
    EXPECT_NE(ErrorOf(R"({"format": "v0", "source": "s", "tables": []})")
                  .find("format: 'v0' is not 'rgbdbench-published/1'"),
              std::string::npos);
}

// A config naming a table that is not there fails when it is read, before any job runs.
TEST(PublishedResults, ConfigReferencesAreCheckedWhenTheConfigIsRead) {
    auto error_of = [](const std::string& reference) {
        try {
            ParseExperimentConfig(
                nlohmann::json::parse(R"({"name": "t", "datasets": [{"path": "d"}],
                "trackers": [{"plugin": "p", "type": "t"}], "published": [")" +
                                      reference + R"("]})"),
                fs::path(RGBDBENCH_CONFIGS_DIR) / "x.json");
        } catch (const Error& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    EXPECT_EQ(error_of("published/otr_cvpr2019.json#ptb_table1"), "");
    EXPECT_NE(error_of("published/otr_cvpr2019.json#ptb_tabel1").find("published[0]: "),
              std::string::npos);
    EXPECT_NE(error_of("published/otr_cvpr2019.json#ptb_tabel1").find("no table 'ptb_tabel1'"),
              std::string::npos);
    EXPECT_NE(error_of("published/nope.json#t").find("cannot open"), std::string::npos)
        << error_of("published/nope.json#t");
}

// The released STC results scored here, with the paper's Table 2 beside them: the two OTR rows
// agree (the reproduction of the paper's AUC column, seen in one table), and the published rows
// are marked, ranked among ours, and bring the paper's attribute columns.
TEST(PublishedResults, StcTableSitsBesideTheReleasedResults) {
    const fs::path data = testing::RepositoryDataDir();
    ResultFolderOptions options;
    options.ground_truth = data / "stc" / "gt";
    options.results = data / "stc" / "results";
    options.profiles = {"stc"};
    ExperimentEvaluation experiment = EvaluateResultFolders(options);
    AddPublishedTable(experiment, ReadPublishedTable({kPaperFile, "stc_table2"}));
    AddPublishedTable(experiment, ReadPublishedTable({kPaperFile, "ptb_table1"}));  // no ptb here

    const ProfileEvaluation& stc = experiment.profiles.at(0);
    const VariantEvaluation* ours = nullptr;
    const VariantEvaluation* paper = nullptr;
    for (const VariantEvaluation& v : stc.variants) {
        if (v.variant == "OTR") (v.published ? paper : ours) = &v;
    }
    ASSERT_TRUE(ours && paper);
    EXPECT_NEAR(ours->evaluation.overall.auc, paper->evaluation.overall.auc, 0.005);

    const Table overall = BuildOverallTable(experiment, stc);
    int marked = 0;
    for (const Row& row : overall.rows) {
        if (!row.published) continue;
        ++marked;
        EXPECT_NE(row.cells[0].text.find(kPublishedMarker), std::string::npos);
        EXPECT_EQ(row.cells[1].text, "n/a");  // success@0.5 is not in the paper's table
    }
    EXPECT_EQ(marked, 8);
    bool sourced = false, left_out = false;
    for (const std::string& note : overall.notes) {
        sourced = sourced || note.find("'stc_table2' (Kart") != std::string::npos;
        left_out = left_out || (note.find("'ptb_table1'") != std::string::npos &&
                                note.find("left out") != std::string::npos);
    }
    EXPECT_TRUE(sourced);
    EXPECT_TRUE(left_out);

    const std::optional<Table> per_attribute =
        BuildCategoryRankTable(experiment, stc, TableScore::kAuc);
    ASSERT_TRUE(per_attribute.has_value());
    ASSERT_EQ(per_attribute->columns.size(), 2u + 10u);  // variant, avg rank, 10 attributes
    EXPECT_EQ(per_attribute->columns[2].header, "IV");
    // Only the published rows have attribute scores, so they are the ranked ones, in the paper's
    // order of Avg. Rank; OTR's attribute ranks give it the best.
    EXPECT_EQ(per_attribute->rows[0].cells[0].text, std::string("OTR") + kPublishedMarker);
    // The released results have no attribute scores: their rows would be all n/a, so a note
    // counts them instead.
    EXPECT_EQ(per_attribute->rows.size(), 8u);
    bool counted = false;
    for (const std::string& note : per_attribute->notes)
        counted = counted || note.find("13 variant(s) without a score") != std::string::npos;
    EXPECT_TRUE(counted);
}

}  // namespace
}  // namespace rgbdbench::harness
