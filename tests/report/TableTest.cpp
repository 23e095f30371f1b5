#include <gtest/gtest.h>

#include <cmath>

#include "harness/report/Table.h"

namespace rgbdbench::harness {
namespace {

Cell Number(double value) { return Cell{FormatFixed(value, 3), value, false}; }
Cell Label(const std::string& text) { return Cell{text, std::nullopt, false}; }

Table ThreeRows() {
    Table table;
    table.id = "t";
    table.columns = {Column{"Variant"}, Column{"AUC", Better::kHigher, true, 3},
                     Column{"Error", Better::kLower, true, 3},
                     Column{"Jobs", Better::kNone, true, 0}};
    table.rows = {Row{{Label("a"), Number(0.7341), Number(0.2), Number(3)}},
                  Row{{Label("b"), Number(0.7339), Number(0.1), Number(1)}},
                  Row{{Label("c"), Number(0.5), Label("failed"), Number(2)}}};
    return table;
}

TEST(Table, BestComparesTheNumbersAsShownSoEqualTextIsATie) {
    Table table = ThreeRows();
    MarkBestInColumns(table);
    EXPECT_TRUE(table.rows[0].cells[1].best);  // 0.7341 and 0.7339 both read 0.734
    EXPECT_TRUE(table.rows[1].cells[1].best);
    EXPECT_FALSE(table.rows[2].cells[1].best);
}

TEST(Table, LowerIsBetterAndCellsWithoutValueAreNeverBest) {
    Table table = ThreeRows();
    MarkBestInColumns(table);
    EXPECT_FALSE(table.rows[0].cells[2].best);
    EXPECT_TRUE(table.rows[1].cells[2].best);
    EXPECT_FALSE(table.rows[2].cells[2].best);
    for (const Row& row : table.rows) {
        EXPECT_FALSE(row.cells[0].best);  // labels
        EXPECT_FALSE(row.cells[3].best);  // Better::kNone
    }
}

TEST(Table, IncompleteRowsDoNotTakePart) {
    Table table = ThreeRows();
    table.rows[1].incomplete = true;
    table.rows[1].cells[1] = Number(0.9);
    MarkBestInColumns(table);
    EXPECT_FALSE(table.rows[1].cells[1].best);
    EXPECT_TRUE(table.rows[0].cells[1].best);
}

TEST(Table, BestInRowsForTransposedTables) {
    Table table;
    table.columns = {Column{"Sequence"}, Column{"x", Better::kHigher, true, 3},
                     Column{"y", Better::kHigher, true, 3}};
    table.rows = {Row{{Label("s1"), Number(0.2), Number(0.4)}},
                  Row{{Label("s2"), Label("failed"), Number(0.1)}}};
    MarkBestInRows(table, Better::kHigher);
    EXPECT_FALSE(table.rows[0].cells[1].best);
    EXPECT_TRUE(table.rows[0].cells[2].best);
    EXPECT_TRUE(table.rows[1].cells[2].best);
}

TEST(Table, RowsOfTheWrongWidthAreRejected) {
    Table table = ThreeRows();
    table.rows[2].cells.pop_back();
    EXPECT_THROW(MarkBestInColumns(table), std::invalid_argument);
}

TEST(Table, FormatFixed) {
    EXPECT_EQ(FormatFixed(0.4936, 3), "0.494");
    EXPECT_EQ(FormatFixed(-0.0001, 3), "0.000");
    EXPECT_EQ(FormatFixed(std::nan(""), 3), "n/a");
    EXPECT_DOUBLE_EQ(DisplayedValue(0.73449, 3), 0.734);
}

}  // namespace
}  // namespace rgbdbench::harness
