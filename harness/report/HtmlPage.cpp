#include "harness/report/HtmlPage.h"
#include "harness/report/MarkupEscape.h"

#include "harness/report/HtmlReporter.h"

namespace rgbdbench::harness {

namespace {

constexpr const char* kStyle = R"(
body { font-family: system-ui, -apple-system, "Segoe UI", "DejaVu Sans", sans-serif;
       margin: 0 auto; max-width: 1500px; padding: 1.5em 2em; color: #222; line-height: 1.4; }
h1 { margin-bottom: 0.2em; }
h2 { margin-top: 2em; border-bottom: 2px solid #ddd; padding-bottom: 0.2em; }
.meta { color: #555; margin: 0.2em 0; }
.warning { background: #fff4d6; border-left: 5px solid #e0a800; padding: 0.6em 1em; margin: 1em 0; }
nav a, .files a { margin-right: 1em; }
.table-wrap { overflow-x: auto; margin: 1.2em 0 0.4em; }
table.results { border-collapse: collapse; font-size: 14px; font-variant-numeric: tabular-nums; }
table.results caption { text-align: left; font-weight: 600; font-size: 15px; padding: 0.3em 0; }
table.results th, table.results td { padding: 4px 9px; border-bottom: 1px solid #e4e4e4;
                                     white-space: nowrap; text-align: left; }
table.results thead th { border-top: 2px solid #333; border-bottom: 1px solid #333; }
table.results tbody tr:last-child > * { border-bottom: 2px solid #333; }
table.results tbody th { text-align: left; font-weight: normal; }
table.results tbody tr:nth-child(even) { background: #f7f7f7; }
table.results .num, table.results th.num { text-align: right; }
table.results strong { color: #000; }
ul.notes { margin: 0.3em 0 1em; padding-left: 1.2em; color: #555; font-size: 13px; }
.figures { display: flex; flex-wrap: wrap; gap: 1.2em; margin: 1.2em 0; }
figure { margin: 0; border: 1px solid #e4e4e4; padding: 0.5em; background: #fff; max-width: 100%; }
figure svg { max-width: 100%; height: auto; display: block; }
figcaption { font-size: 13px; color: #555; }
details { margin: 1em 0; }
summary { cursor: pointer; font-weight: 600; }
)";

std::string RenderFigures(const std::vector<HtmlFigure>& figures) {
    std::string out = "<div class=\"figures\">\n";
    for (const HtmlFigure& figure : figures) {
        out += "<figure>\n" + figure.svg_element + "<figcaption>" + EscapeMarkup(figure.caption) +
               " &mdash; <a href=\"" + EscapeMarkup(figure.svg_file) + "\">SVG</a> <a href=\"" +
               EscapeMarkup(figure.png_file) + "\">PNG</a></figcaption>\n</figure>\n";
    }
    return out + "</div>\n";
}

std::string RenderTables(const std::vector<Table>& tables) {
    const HtmlReporter reporter;
    std::string out;
    for (const Table& table : tables) {
        out += "<div class=\"table-wrap\">\n" + reporter.Render(table) + "</div>\n";
    }
    return out;
}

std::string Collapsed(const std::string& summary, const std::string& content) {
    return "<details>\n<summary>" + EscapeMarkup(summary) + "</summary>\n" + content +
           "</details>\n";
}

}  // namespace

std::string RenderHtmlPage(const ExperimentEvaluation& experiment,
                           const std::vector<HtmlSection>& sections,
                           const std::vector<std::string>& files) {
    const std::string title = experiment.name.empty() ? "rgbdbench report" : experiment.name;
    std::string out = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
                      "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
                      "<title>" +
                      EscapeMarkup(title) + "</title>\n<style>" + kStyle +
                      "</style>\n</head>\n<body>\n";
    out += "<h1>" + EscapeMarkup(title) + "</h1>\n";
    if (!experiment.dataset_description.empty()) {
        out += "<p class=\"meta\">" + EscapeMarkup(experiment.dataset_description) + "</p>\n";
    }
    if (!experiment.ground_truth_note.empty()) {
        out += "<div class=\"warning\"><strong>Ground truth is a reference tracker's output, not "
               "annotation:</strong> " +
               EscapeMarkup(experiment.ground_truth_note) + "</div>\n";
    }
    if (sections.size() > 1) {
        out += "<nav>Profiles: ";
        for (const HtmlSection& section : sections) {
            out += "<a href=\"#profile-" + EscapeMarkup(section.profile) + "\">" +
                   EscapeMarkup(section.profile) + "</a>";
        }
        out += "</nav>\n";
    }
    if (!files.empty()) {
        out += "<p class=\"files\">Files: ";
        for (const std::string& file : files) {
            out += "<a href=\"" + EscapeMarkup(file) + "\">" + EscapeMarkup(file) + "</a>";
        }
        out += "</p>\n";
    }
    for (const HtmlSection& section : sections) {
        out += "<section id=\"profile-" + EscapeMarkup(section.profile) + "\">\n<h2>Profile " +
               EscapeMarkup(section.profile) + "</h2>\n";
        if (!section.description.empty()) {
            out += "<p class=\"meta\">" + EscapeMarkup(section.description) + "</p>\n";
        }
        out += RenderTables(section.tables);
        if (!section.figures.empty()) out += RenderFigures(section.figures);
        if (!section.collapsed_figures.empty()) {
            out += Collapsed(
                "Plots per category (" + std::to_string(section.collapsed_figures.size()) + ")",
                RenderFigures(section.collapsed_figures));
        }
        for (const Table& table : section.collapsed_tables) {
            out += Collapsed(table.title + " (" + std::to_string(table.rows.size()) + " rows)",
                             RenderTables({table}));
        }
        out += "</section>\n";
    }
    return out + "</body>\n</html>\n";
}

}  // namespace rgbdbench::harness
