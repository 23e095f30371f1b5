#include "harness/report/CsvReporter.h"

namespace rgbdbench::harness {

namespace {

std::string CsvField(const std::string& text) {
    if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
    std::string quoted = "\"";
    for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
    return quoted + "\"";
}

template <typename Items, typename TextOf>
std::string CsvLine(const Items& items, TextOf text_of) {
    std::string line;
    for (size_t i = 0; i < items.size(); ++i) line += (i ? "," : "") + CsvField(text_of(items[i]));
    return line + "\r\n";
}

}  // namespace

std::string CsvReporter::Render(const Table& table) const {
    CheckTable(table);
    std::string out = CsvLine(table.columns, [](const Column& c) { return c.header; });
    for (const Row& row : table.rows) {
        out += CsvLine(row.cells, [](const Cell& c) { return c.text; });
    }
    return out;
}

}  // namespace rgbdbench::harness
