// A <table> fragment (caption, header, body, notes) for the report page; best values in
// <strong>, numeric cells class "num".
#pragma once

#include <string>

#include "harness/report/TableReporter.h"

namespace rgbdbench::harness {

class HtmlReporter : public TableReporter {
public:
    std::string FileExtension() const override { return "html"; }
    std::string Render(const Table& table) const override;
};

}  // namespace rgbdbench::harness
