// The text formats of one small literal evaluation, character for character.
#include <gtest/gtest.h>

#include "TestEvaluations.h"
#include "harness/report/ConsoleReporter.h"
#include "harness/report/CsvReporter.h"
#include "harness/report/HtmlReporter.h"
#include "harness/report/JsonReporter.h"
#include "harness/report/LatexReporter.h"
#include "harness/report/MarkdownReporter.h"
#include "harness/report/TableBuilders.h"

namespace rgbdbench::harness {
namespace {

// SmallExperiment's per-category table, with a variant name full of specials.
Table CategoryTable() {
    ExperimentEvaluation experiment = report_test::SmallExperiment();
    experiment.profiles[0].variants[1].variant = "csr&co \"50%\", #2";
    return *BuildCategoryRankTable(experiment, experiment.profiles[0], TableScore::kSuccessRate);
}

const char* kRankNote =
    "Cells: Success@0.5 (rank in that category). Rank 1 = best; equal scores (as shown) share "
    "the better rank (competition ranking: 1, 2, 2, 4). Avg. Rank = mean rank over the 2 "
    "categories.";

TEST(MarkdownReporter, PipeTableWithBoldBestAndNotes) {
    const std::string expected = std::string() +
                                 "### Success@0.5 per category (profile ptb)\n"
                                 "\n"
                                 "| Variant | Avg. Rank | human | rigid |\n"
                                 "| :--- | ---: | ---: | ---: |\n"
                                 "| otr\\_1 | **1.50** | **0.900 (1)** | 0.500 (2) |\n"
                                 "| csr&co \"50%\", #2 | **1.50** | 0.700 (2) | **0.600 (1)** |\n"
                                 "| broken | failed | failed | failed |\n"
                                 "\n"
                                 "- Metric profile 'ptb': test profile, IoU >= 0.5\n"
                                 "- Data: 2 sequences\n"
                                 "- broken: 2 of 2 jobs failed (a, b); no scores\n"
                                 "- " +
                                 kRankNote + "\n";
    EXPECT_EQ(MarkdownReporter().Render(CategoryTable()), expected);
}

TEST(MarkdownReporter, EscapesTableAndInlineSyntax) {
    Table table;
    table.title = "t";
    table.columns = {Column{"a|b"}};
    table.rows = {Row{{Cell{"*x* <b> [y] <= 2", std::nullopt, false}}}};
    EXPECT_EQ(MarkdownReporter().Render(table),
              "### t\n\n| a\\|b |\n| :--- |\n| \\*x\\* \\<b> \\[y\\] <= 2 |\n");
}

TEST(CsvReporter, Rfc4180QuotingAndCrlf) {
    EXPECT_EQ(CsvReporter().Render(CategoryTable()),
              "Variant,Avg. Rank,human,rigid\r\n"
              "otr_1,1.50,0.900 (1),0.500 (2)\r\n"
              "\"csr&co \"\"50%\"\", #2\",1.50,0.700 (2),0.600 (1)\r\n"
              "broken,failed,failed,failed\r\n");
}

TEST(CsvReporter, QuotesLineBreaks) {
    Table table;
    table.columns = {Column{"x"}};
    table.rows = {Row{{Cell{"two\nlines", std::nullopt, false}}}};
    EXPECT_EQ(CsvReporter().Render(table), "x\r\n\"two\nlines\"\r\n");
}

TEST(LatexReporter, BooktabsWithBoldBestAndEscapedSpecials) {
    const std::string expected =
        std::string() +
        "% Success@0.5 per category (profile ptb) (needs \\usepackage{booktabs})\n"
        "\\begin{table}[t]\n"
        "\\centering\n"
        "\\caption{Success@0.5 per category (profile ptb)}\n"
        "\\label{tab:ptb_per_category}\n"
        "\\begin{tabular}{lrrr}\n"
        "\\toprule\n"
        "Variant & Avg. Rank & human & rigid \\\\\n"
        "\\midrule\n"
        "otr\\_1 & \\textbf{1.50} & \\textbf{0.900 (1)} & 0.500 (2) \\\\\n"
        "csr\\&co \"50\\%\", \\#2 & \\textbf{1.50} & 0.700 (2) & \\textbf{0.600 (1)} \\\\\n"
        "broken & failed & failed & failed \\\\\n"
        "\\bottomrule\n"
        "\\end{tabular}\n"
        "\n"
        "\\smallskip\n"
        "{\\footnotesize\n"
        "Metric profile 'ptb': test profile, IoU \\textgreater{}= 0.5\\par\n"
        "Data: 2 sequences\\par\n"
        "broken: 2 of 2 jobs failed (a, b); no scores\\par\n" +
        kRankNote +
        "\\par\n"
        "}\n"
        "\\end{table}\n";
    EXPECT_EQ(LatexReporter().Render(CategoryTable()), expected);
}

TEST(LatexReporter, EscapesEveryLatexSpecialAndTheMarkers) {
    Table table;
    table.id = "x";
    table.columns = {Column{"h"}};
    table.rows = {Row{{Cell{std::string("a\\b{c}~^$") + kPublishedMarker, std::nullopt, false}}}};
    const std::string tex = LatexReporter().Render(table);
    EXPECT_NE(tex.find("a\\textbackslash{}b\\{c\\}\\textasciitilde{}\\textasciicircum{}\\$"
                       "\\textsuperscript{\\textdagger} \\\\\n"),
              std::string::npos)
        << tex;
}

TEST(ConsoleReporter, AlignsColumnsAndMarksTheBest) {
    Table table;
    table.title = "T";
    table.columns = {Column{"Variant"}, Column{"AUC", Better::kHigher, true, 3}};
    table.rows = {Row{{Cell{"long_name\xE2\x80\xA0", std::nullopt, false}, Cell{"0.5", 0.5, true}}},
                  Row{{Cell{"b", std::nullopt, false}, Cell{"failed", std::nullopt, false}}}};
    table.notes = {"note"};
    EXPECT_EQ(ConsoleReporter().Render(table), "T\n"
                                               "Variant         AUC\n"
                                               "----------  -------\n"
                                               "long_name\xE2\x80\xA0     0.5*\n"
                                               "b           failed\n"
                                               "  note\n"
                                               "  * best\n");
}

TEST(JsonReporter, TableAsData) {
    const nlohmann::json json = JsonReporter::ToJson(CategoryTable());
    EXPECT_EQ(json["id"], "ptb_per_category");
    EXPECT_EQ(json["columns"][1],
              (nlohmann::json{{"header", "Avg. Rank"}, {"better", "lower"}, {"numeric", true}}));
    EXPECT_EQ(json["rows"][0]["cells"][2],
              (nlohmann::json{{"text", "0.900 (1)"}, {"value", 0.9}, {"best", true}}));
    // The failed variant's cells have no value: null, not 0.
    EXPECT_TRUE(json["rows"][2]["cells"][1]["value"].is_null());
    EXPECT_EQ(json["notes"].size(), 4u);
    const auto document = nlohmann::json::parse(JsonReporter().RenderDocument({CategoryTable()}));
    EXPECT_EQ(document["schema_version"], 1);
    EXPECT_EQ(document["tables"].size(), 1u);
}

TEST(HtmlReporter, EscapesAndMarksTheBest) {
    const std::string html = HtmlReporter().Render(CategoryTable());
    EXPECT_NE(html.find("<th scope=\"row\">csr&amp;co &quot;50%&quot;, #2</th>"),
              std::string::npos);
    EXPECT_NE(html.find("<td class=\"num\"><strong>0.900 (1)</strong></td>"), std::string::npos);
    EXPECT_NE(html.find("<td class=\"num\">failed</td>"), std::string::npos);
}

TEST(TableReporter, FactoryKnowsEveryFormatAndNamesThemOnError) {
    for (const std::string& format : TableReporterFormats()) {
        EXPECT_FALSE(MakeTableReporter(format)->FileExtension().empty()) << format;
    }
    try {
        MakeTableReporter("pdf");
        FAIL() << "no exception";
    } catch (const std::invalid_argument& error) {
        EXPECT_NE(std::string(error.what()).find("markdown, csv, latex"), std::string::npos);
    }
}

}  // namespace
}  // namespace rgbdbench::harness
