#include "harness/report/HtmlReporter.h"
#include "harness/report/MarkupEscape.h"

namespace rgbdbench::harness {

std::string HtmlReporter::Render(const Table& table) const {
    CheckTable(table);
    auto cell_class = [&](size_t c) { return table.columns[c].numeric ? " class=\"num\"" : ""; };
    std::string out = "<table class=\"results\" id=\"" + EscapeMarkup(table.id) + "\">\n";
    out += "<caption>" + EscapeMarkup(table.title) + "</caption>\n<thead><tr>";
    for (size_t c = 0; c < table.columns.size(); ++c) {
        out += std::string("<th") + cell_class(c) + ">" + EscapeMarkup(table.columns[c].header) +
               "</th>";
    }
    out += "</tr></thead>\n<tbody>\n";
    for (const Row& row : table.rows) {
        out += "<tr>";
        for (size_t c = 0; c < row.cells.size(); ++c) {
            const Cell& cell = row.cells[c];
            const std::string text = EscapeMarkup(cell.text);
            out += std::string(c == 0 ? "<th scope=\"row\">"
                                      : "<td" + std::string(cell_class(c)) + ">") +
                   (cell.best ? "<strong>" + text + "</strong>" : text) +
                   (c == 0 ? "</th>" : "</td>");
        }
        out += "</tr>\n";
    }
    out += "</tbody>\n</table>\n";
    if (!table.notes.empty()) {
        out += "<ul class=\"notes\">\n";
        for (const std::string& note : table.notes) out += "<li>" + EscapeMarkup(note) + "</li>\n";
        out += "</ul>\n";
    }
    return out;
}

}  // namespace rgbdbench::harness
