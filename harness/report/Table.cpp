#include "harness/report/Table.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace rgbdbench::harness {

namespace {

// True when a beats b in the given direction (as displayed).
bool Beats(double a, double b, Better better) { return better == Better::kHigher ? a > b : a < b; }

}  // namespace

void CheckTable(const Table& table) {
    for (size_t r = 0; r < table.rows.size(); ++r) {
        if (table.rows[r].cells.size() != table.columns.size()) {
            throw std::invalid_argument("table '" + table.id + "': row " + std::to_string(r) +
                                        " has " + std::to_string(table.rows[r].cells.size()) +
                                        " cells for " + std::to_string(table.columns.size()) +
                                        " columns");
        }
    }
}

std::string FormatFixed(double value, int decimals) {
    if (!std::isfinite(value)) return "n/a";
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
    std::string text = buffer;
    if (text.find_first_not_of("-0.") == std::string::npos && text[0] == '-') text.erase(0, 1);
    return text;
}

double DisplayedValue(double value, int decimals) {
    return std::isfinite(value) ? std::stod(FormatFixed(value, decimals)) : value;
}

void MarkBestInColumns(Table& table) {
    CheckTable(table);
    for (size_t c = 1; c < table.columns.size(); ++c) {
        const Column& column = table.columns[c];
        if (column.better == Better::kNone) continue;
        std::optional<double> best;
        for (const Row& row : table.rows) {
            const auto& value = row.cells[c].value;
            if (row.incomplete || !value) continue;
            const double shown = DisplayedValue(*value, column.decimals);
            if (!best || Beats(shown, *best, column.better)) best = shown;
        }
        for (Row& row : table.rows) {
            Cell& cell = row.cells[c];
            cell.best = best && !row.incomplete && cell.value &&
                        DisplayedValue(*cell.value, column.decimals) == *best;
        }
    }
}

void MarkBestInRows(Table& table, Better better) {
    CheckTable(table);
    if (better == Better::kNone) return;
    for (Row& row : table.rows) {
        std::optional<double> best;
        for (size_t c = 1; c < row.cells.size(); ++c) {
            const auto& value = row.cells[c].value;
            if (!value) continue;
            const double shown = DisplayedValue(*value, table.columns[c].decimals);
            if (!best || Beats(shown, *best, better)) best = shown;
        }
        for (size_t c = 1; c < row.cells.size(); ++c) {
            Cell& cell = row.cells[c];
            cell.best = best && cell.value &&
                        DisplayedValue(*cell.value, table.columns[c].decimals) == *best;
        }
    }
}

}  // namespace rgbdbench::harness
