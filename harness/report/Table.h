// The table model every reporter renders: builders compute the numbers and their text once,
// reporters (Markdown, CSV, LaTeX, console, JSON, HTML) only lay the same cells out.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace rgbdbench::harness {

// Marker appended to the label of a row scored on fewer sequences than the others because some
// of its jobs failed; such rows are never ranked nor marked best.
inline constexpr const char* kIncompleteMarker = "\xE2\x80\xA1";  // U+2021 double dagger

// Invariant: value is set only for a cell that holds a comparable number; a failure or a
// missing number has text ("failed", "n/a") and no value, so it can never pass for a zero.
struct Cell {
    std::string text;             // as displayed, e.g. "0.734", "0.734 (2)", "failed"
    std::optional<double> value;  // the number behind text, used to rank and to mark the best
    bool best = false;            // best in its column (or, for transposed tables, its row)
};

enum class Better {
    kNone,    // a label or a count: nothing is best
    kHigher,  // success, AUC, precision, fps
    kLower,   // error rates, ranks
};

struct Column {
    std::string header;
    Better better = Better::kNone;
    bool numeric = false;  // right-aligned
    // Decimals the column's numbers are shown with. Best values and ranks compare the numbers
    // as shown, so two cells that read the same are tied, as a reader checking the table sees.
    int decimals = 3;
};

struct Row {
    std::vector<Cell> cells;  // one per column; cells[0] is the row's label
    bool published = false;   // numbers copied from a paper (label carries kPublishedMarker,
                              // harness/eval/ExperimentEvaluation.h)
    bool incomplete = false;  // some jobs failed (label carries kIncompleteMarker)
};

// Invariant: every row has exactly columns.size() cells (CheckTable).
struct Table {
    std::string id;     // file stem, e.g. "ptb_overall"
    std::string title;  // one line
    std::vector<Column> columns;
    std::vector<Row> rows;
    std::vector<std::string> notes;  // footnotes printed under the table, in order
};

// Throws std::invalid_argument naming the table and row when a row's width differs from the
// header's.
void CheckTable(const Table& table);

// Sets Cell::best on the best value of every column whose Better is not kNone; ties are all
// best. Rows that are incomplete do not take part. Label cells (column 0) are never best.
void MarkBestInColumns(Table& table);
// The same along rows, for tables whose columns are the competitors (per-sequence table): the
// best of columns 1.. in every row whose columns have a Better direction.
void MarkBestInRows(Table& table, Better better);

// Fixed-point text of a number ("0.734"), the one formatting every table uses.
std::string FormatFixed(double value, int decimals);
// The number as FormatFixed shows it, for comparisons.
double DisplayedValue(double value, int decimals);

}  // namespace rgbdbench::harness
