#include "harness/report/Report.h"

#include <stdexcept>
#include <string>

#include "harness/common/AtomicFile.h"
#include "harness/report/ConsoleReporter.h"
#include "harness/report/CsvReporter.h"
#include "harness/report/EvaluationJson.h"
#include "harness/report/HtmlPage.h"
#include "harness/report/JsonReporter.h"
#include "harness/report/LatexReporter.h"
#include "harness/report/MarkdownReporter.h"
#include "harness/report/PlotRenderer.h"
#include "harness/report/PngCanvas.h"
#include "harness/report/SvgCanvas.h"
#include "harness/report/TableBuilders.h"

namespace rgbdbench::harness {

namespace fs = std::filesystem;

namespace {

// Longer per-sequence tables are folded away on the page (<details>).
constexpr size_t kOpenRowsMax = 20;

// Collects what a report writes, relative to its folder.
class ReportWriter {
public:
    explicit ReportWriter(fs::path out_dir) : out_dir_(std::move(out_dir)) {}

    void Write(const std::string& relative, std::string_view bytes) {
        const fs::path path = out_dir_ / relative;
        fs::create_directories(path.parent_path());
        WriteFileAtomically(path, bytes);
        written_.push_back(path);
    }
    std::vector<fs::path> Written() const { return written_; }

private:
    fs::path out_dir_;
    std::vector<fs::path> written_;
};

std::string MarkdownHeader(const ExperimentEvaluation& experiment) {
    std::string out =
        "# " + (experiment.name.empty() ? "rgbdbench report" : experiment.name) + "\n\n";
    if (!experiment.dataset_description.empty()) out += experiment.dataset_description + "\n\n";
    if (!experiment.ground_truth_note.empty()) {
        out += "> **Ground truth is a reference tracker's output, not annotation:** " +
               experiment.ground_truth_note + "\n\n";
    }
    return out;
}

}  // namespace

std::vector<fs::path> WriteReport(const ExperimentEvaluation& experiment, const fs::path& out_dir) {
    fs::create_directories(out_dir);
    ReportWriter writer(out_dir);
    const std::vector<ProfileTables> all_tables = BuildReportTables(experiment);

    const MarkdownReporter markdown;
    const CsvReporter csv;
    const LatexReporter latex;
    std::string report_md = MarkdownHeader(experiment);
    std::vector<Table> every_table;
    std::vector<HtmlSection> sections;
    for (size_t p = 0; p < all_tables.size(); ++p) {
        const ProfileTables& tables = all_tables[p];
        const ProfileEvaluation& profile = experiment.profiles[p];
        HtmlSection section{tables.profile, profile.profile.description, {}, {}, {}, {}};
        report_md += "## Profile " + tables.profile + "\n\n";
        auto add_table = [&](const Table& table, bool collapsed) {
            writer.Write("tables/" + table.id + "." + csv.FileExtension(), csv.Render(table));
            writer.Write("tables/" + table.id + "." + latex.FileExtension(), latex.Render(table));
            report_md += markdown.Render(table) + "\n";
            every_table.push_back(table);
            (collapsed ? section.collapsed_tables : section.tables).push_back(table);
        };
        add_table(tables.overall, false);
        if (tables.per_dataset) add_table(*tables.per_dataset, false);
        if (tables.per_category) add_table(*tables.per_category, false);
        if (tables.per_sequence) {
            add_table(*tables.per_sequence, tables.per_sequence->rows.size() > kOpenRowsMax);
        }
        for (const Plot& plot : BuildProfilePlots(experiment, profile)) {
            SvgCanvas svg;
            RenderPlot(plot, svg);
            PngCanvas png;
            RenderPlot(plot, png);
            const std::string svg_file = "plots/" + plot.id + ".svg";
            const std::string png_file = "plots/" + plot.id + ".png";
            writer.Write(svg_file, svg.Document());
            const std::vector<std::uint8_t> png_bytes = png.EncodePng();
            writer.Write(png_file, std::string_view(reinterpret_cast<const char*>(png_bytes.data()),
                                                    png_bytes.size()));
            const HtmlFigure figure{plot.title + " (" + plot.subtitle + ")", svg.Element(),
                                    svg_file, png_file};
            if (plot.category.empty()) {
                report_md += "![" + plot.title + "](" + svg_file + ")\n";
                section.figures.push_back(figure);
            } else {
                section.collapsed_figures.push_back(figure);
            }
        }
        report_md += "\n";
        sections.push_back(std::move(section));
    }
    writer.Write("report.md", report_md);
    writer.Write("tables.json", JsonReporter().RenderDocument(every_table));
    writer.Write("evaluation.json", ExperimentToJson(experiment).dump(2) + "\n");
    writer.Write("index.html", RenderHtmlPage(experiment, sections,
                                              {"report.md", "evaluation.json", "tables.json"}));
    return writer.Written();
}

void PrintReport(const ExperimentEvaluation& experiment, std::ostream& out) {
    const ConsoleReporter console;
    bool first = true;
    for (const ProfileTables& tables : BuildReportTables(experiment)) {
        for (const Table* table :
             {&tables.overall, tables.per_dataset ? &*tables.per_dataset : nullptr,
              tables.per_category ? &*tables.per_category : nullptr}) {
            if (!table) continue;
            out << (first ? "" : "\n") << console.Render(*table);
            first = false;
        }
    }
}

}  // namespace rgbdbench::harness
