// The table as data: columns with their direction, cells with text, value (absent for failed /
// n/a) and best flag. A document is {"schema_version": 1, "tables": [...]}.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "harness/report/TableReporter.h"

namespace rgbdbench::harness {

class JsonReporter : public TableReporter {
public:
    std::string FileExtension() const override { return "json"; }
    std::string Render(const Table& table) const override;
    std::string RenderDocument(const std::vector<Table>& tables) const override;
    static nlohmann::json ToJson(const Table& table);
};

}  // namespace rgbdbench::harness
