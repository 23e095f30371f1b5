#include "harness/report/ConsoleReporter.h"

#include <algorithm>

namespace rgbdbench::harness {

namespace {

constexpr const char* kBestMark = "*";
constexpr const char* kColumnGap = "  ";

// Width on a terminal: UTF-8 code points (the markers are one column wide each).
size_t DisplayWidth(const std::string& text) {
    return static_cast<size_t>(std::count_if(text.begin(), text.end(), [](char c) {
        return (static_cast<unsigned char>(c) & 0xC0) != 0x80;
    }));
}

std::string Pad(const std::string& text, size_t width, bool right_align) {
    const std::string padding(width - std::min(width, DisplayWidth(text)), ' ');
    return right_align ? padding + text : text + padding;
}

}  // namespace

std::string ConsoleReporter::Render(const Table& table) const {
    CheckTable(table);
    const size_t n = table.columns.size();
    // A column with a best cell keeps one place for the mark, so its numbers stay aligned.
    std::vector<bool> has_best(n, false);
    for (const Row& row : table.rows) {
        for (size_t c = 0; c < n; ++c) has_best[c] = has_best[c] || row.cells[c].best;
    }
    auto cell_text = [&](const Cell& cell, size_t c) {
        if (!has_best[c]) return cell.text;
        return cell.text + (cell.best ? kBestMark : " ");
    };
    std::vector<size_t> widths(n);
    for (size_t c = 0; c < n; ++c) widths[c] = DisplayWidth(table.columns[c].header);
    for (const Row& row : table.rows) {
        for (size_t c = 0; c < n; ++c) {
            widths[c] = std::max(widths[c], DisplayWidth(cell_text(row.cells[c], c)));
        }
    }
    auto line = [&](auto text_of) {
        std::string out;
        for (size_t c = 0; c < n; ++c) {
            std::string padded = Pad(text_of(c), widths[c], table.columns[c].numeric);
            if (c + 1 == n) padded.erase(padded.find_last_not_of(' ') + 1);
            out += (c ? kColumnGap : "") + padded;
        }
        return out + "\n";
    };
    std::string out = table.title + "\n";
    out += line([&](size_t c) { return table.columns[c].header; });
    out += line([&](size_t c) { return std::string(widths[c], '-'); });
    for (const Row& row : table.rows) {
        out += line([&](size_t c) { return cell_text(row.cells[c], c); });
    }
    for (const std::string& note : table.notes) out += "  " + note + "\n";
    if (std::find(has_best.begin(), has_best.end(), true) != has_best.end()) {
        out += std::string("  ") + kBestMark + " best\n";
    }
    return out;
}

}  // namespace rgbdbench::harness
