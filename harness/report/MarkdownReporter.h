// GitHub pipe tables; the best value of a column in bold; notes as a list.
#pragma once

#include <string>

#include "harness/report/TableReporter.h"

namespace rgbdbench::harness {

class MarkdownReporter : public TableReporter {
public:
    std::string FileExtension() const override { return "md"; }
    std::string Render(const Table& table) const override;
};

}  // namespace rgbdbench::harness
