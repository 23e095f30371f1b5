// The self-contained report page (index.html): every table, and the plots inlined as SVG.
#pragma once

#include <string>
#include <vector>

#include "harness/eval/ExperimentEvaluation.h"
#include "harness/report/Table.h"

namespace rgbdbench::harness {

// One plot as the page shows it.
struct HtmlFigure {
    std::string caption;
    std::string svg_element;  // the <svg> element, inlined
    std::string svg_file;     // links, relative to the page
    std::string png_file;
};

// One profile's part of the page.
struct HtmlSection {
    std::string profile;
    std::string description;
    std::vector<Table> tables;                  // shown open
    std::vector<Table> collapsed_tables;        // long ones, in <details>
    std::vector<HtmlFigure> figures;            // shown open (overall plots)
    std::vector<HtmlFigure> collapsed_figures;  // in <details> (per-category plots)
};

// The whole page; `files` are linked from its header (e.g. report.md, evaluation.json).
std::string RenderHtmlPage(const ExperimentEvaluation& experiment,
                           const std::vector<HtmlSection>& sections,
                           const std::vector<std::string>& files);

}  // namespace rgbdbench::harness
