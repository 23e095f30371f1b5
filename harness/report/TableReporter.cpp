#include "harness/report/TableReporter.h"

#include <stdexcept>

#include "harness/report/ConsoleReporter.h"
#include "harness/report/CsvReporter.h"
#include "harness/report/HtmlReporter.h"
#include "harness/report/JsonReporter.h"
#include "harness/report/LatexReporter.h"
#include "harness/report/MarkdownReporter.h"

namespace rgbdbench::harness {

std::string TableReporter::RenderDocument(const std::vector<Table>& tables) const {
    std::string document;
    for (size_t i = 0; i < tables.size(); ++i) document += (i ? "\n" : "") + Render(tables[i]);
    return document;
}

std::unique_ptr<TableReporter> MakeTableReporter(const std::string& format) {
    if (format == "markdown") return std::make_unique<MarkdownReporter>();
    if (format == "csv") return std::make_unique<CsvReporter>();
    if (format == "latex") return std::make_unique<LatexReporter>();
    if (format == "console") return std::make_unique<ConsoleReporter>();
    if (format == "json") return std::make_unique<JsonReporter>();
    if (format == "html") return std::make_unique<HtmlReporter>();
    std::string valid;
    for (const std::string& name : TableReporterFormats())
        valid += (valid.empty() ? "" : ", ") + name;
    throw std::invalid_argument("unknown table format '" + format + "' (valid: " + valid + ")");
}

std::vector<std::string> TableReporterFormats() {
    return {"markdown", "csv", "latex", "console", "json", "html"};
}

}  // namespace rgbdbench::harness
