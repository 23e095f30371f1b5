// RFC 4180: header line and one line per row, CRLF line ends, fields quoted when they hold a
// comma, quote or line break (quotes doubled). Data only: titles, notes and best marks are not
// part of the CSV, they are in the .md/.tex/.html.
#pragma once

#include <string>

#include "harness/report/TableReporter.h"

namespace rgbdbench::harness {

class CsvReporter : public TableReporter {
public:
    std::string FileExtension() const override { return "csv"; }
    std::string Render(const Table& table) const override;
};

}  // namespace rgbdbench::harness
