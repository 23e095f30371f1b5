#include "harness/report/JsonReporter.h"

namespace rgbdbench::harness {

namespace {

constexpr int kTablesSchemaVersion = 1;

const char* BetterName(Better better) {
    switch (better) {
        case Better::kHigher: return "higher";
        case Better::kLower: return "lower";
        case Better::kNone: break;
    }
    return "none";
}

}  // namespace

nlohmann::json JsonReporter::ToJson(const Table& table) {
    CheckTable(table);
    nlohmann::json columns = nlohmann::json::array();
    for (const Column& column : table.columns) {
        columns.push_back({{"header", column.header},
                           {"better", BetterName(column.better)},
                           {"numeric", column.numeric}});
    }
    nlohmann::json rows = nlohmann::json::array();
    for (const Row& row : table.rows) {
        nlohmann::json cells = nlohmann::json::array();
        for (const Cell& cell : row.cells) {
            nlohmann::json json_cell = {{"text", cell.text}, {"best", cell.best}};
            // A failure or a missing number has no value: null, never 0.
            json_cell["value"] = cell.value ? nlohmann::json(*cell.value) : nlohmann::json();
            cells.push_back(std::move(json_cell));
        }
        rows.push_back({{"cells", std::move(cells)},
                        {"published", row.published},
                        {"incomplete", row.incomplete}});
    }
    return {{"id", table.id},
            {"title", table.title},
            {"columns", std::move(columns)},
            {"rows", std::move(rows)},
            {"notes", table.notes}};
}

std::string JsonReporter::Render(const Table& table) const { return ToJson(table).dump(2) + "\n"; }

std::string JsonReporter::RenderDocument(const std::vector<Table>& tables) const {
    nlohmann::json document = {{"schema_version", kTablesSchemaVersion},
                               {"tables", nlohmann::json::array()}};
    for (const Table& table : tables) document["tables"].push_back(ToJson(table));
    return document.dump(2) + "\n";
}

}  // namespace rgbdbench::harness
