// The one interface every table format implements: Markdown, CSV, LaTeX, console, JSON, HTML.
// Reporters only lay out a Table's cells; they never compute or reformat a number.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "harness/report/Table.h"

namespace rgbdbench::harness {

class TableReporter {
public:
    virtual ~TableReporter() = default;
    // File name extension without the dot ("md", "csv", "tex", "txt", "json", "html").
    virtual std::string FileExtension() const = 0;
    virtual std::string Render(const Table& table) const = 0;
    // Several tables in one document; by default each rendered, separated by a blank line.
    virtual std::string RenderDocument(const std::vector<Table>& tables) const;
};

// "markdown", "csv", "latex", "console", "json" or "html". Throws std::invalid_argument naming
// the valid formats for any other name.
std::unique_ptr<TableReporter> MakeTableReporter(const std::string& format);
std::vector<std::string> TableReporterFormats();

}  // namespace rgbdbench::harness
