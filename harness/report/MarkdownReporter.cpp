#include "harness/report/MarkdownReporter.h"

#include <cctype>

namespace rgbdbench::harness {

namespace {

// Backslash-escapes what GitHub Markdown would read as table or inline syntax; '<' only where
// it could open an HTML tag.
std::string EscapeMarkdown(const std::string& text) {
    std::string escaped;
    for (size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        const char next = i + 1 < text.size() ? text[i + 1] : ' ';
        const bool opens_tag = c == '<' && (std::isalpha(static_cast<unsigned char>(next)) ||
                                            next == '/' || next == '!' || next == '?');
        if (opens_tag || std::string("\\|*_`[]").find(c) != std::string::npos) escaped += '\\';
        escaped += c == '\n' ? ' ' : c;
    }
    return escaped;
}

std::string MarkdownCell(const Cell& cell) {
    const std::string text = EscapeMarkdown(cell.text);
    return cell.best ? "**" + text + "**" : text;
}

}  // namespace

std::string MarkdownReporter::Render(const Table& table) const {
    CheckTable(table);
    std::string out = "### " + EscapeMarkdown(table.title) + "\n\n|";
    for (const Column& column : table.columns) out += " " + EscapeMarkdown(column.header) + " |";
    out += "\n|";
    for (const Column& column : table.columns) out += column.numeric ? " ---: |" : " :--- |";
    out += "\n";
    for (const Row& row : table.rows) {
        out += "|";
        for (const Cell& cell : row.cells) out += " " + MarkdownCell(cell) + " |";
        out += "\n";
    }
    if (!table.notes.empty()) out += "\n";
    for (const std::string& note : table.notes) out += "- " + EscapeMarkdown(note) + "\n";
    return out;
}

}  // namespace rgbdbench::harness
