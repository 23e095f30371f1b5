// A booktabs table float (\toprule/\midrule/\bottomrule) with caption and label, best values in
// \textbf, LaTeX specials escaped, notes in footnotesize under the tabular.
#pragma once

#include <string>

#include "harness/report/TableReporter.h"

namespace rgbdbench::harness {

class LatexReporter : public TableReporter {
public:
    std::string FileExtension() const override { return "tex"; }
    std::string Render(const Table& table) const override;
};

}  // namespace rgbdbench::harness
