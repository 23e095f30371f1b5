// Aligned plain text for the terminal: numeric columns right-aligned, the best value followed
// by '*'.
#pragma once

#include <string>

#include "harness/report/TableReporter.h"

namespace rgbdbench::harness {

class ConsoleReporter : public TableReporter {
public:
    std::string FileExtension() const override { return "txt"; }
    std::string Render(const Table& table) const override;
};

}  // namespace rgbdbench::harness
