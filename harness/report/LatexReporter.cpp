#include "harness/report/LatexReporter.h"

#include <map>

#include "harness/eval/ExperimentEvaluation.h"

namespace rgbdbench::harness {

namespace {

std::string EscapeLatex(const std::string& text) {
    static const std::map<std::string, std::string> kSpecials = {
        {"\\", "\\textbackslash{}"},
        {"&", "\\&"},
        {"%", "\\%"},
        {"$", "\\$"},
        {"#", "\\#"},
        {"_", "\\_"},
        {"{", "\\{"},
        {"}", "\\}"},
        {"~", "\\textasciitilde{}"},
        {"^", "\\textasciicircum{}"},
        {"<", "\\textless{}"},
        {">", "\\textgreater{}"},
        {"\n", " "},
        {kPublishedMarker, "\\textsuperscript{\\textdagger}"},
        {kIncompleteMarker, "\\textsuperscript{\\textdaggerdbl}"},
    };
    std::string escaped;
    for (size_t i = 0; i < text.size();) {
        bool replaced = false;
        for (const auto& [special, replacement] : kSpecials) {
            if (text.compare(i, special.size(), special) == 0) {
                escaped += replacement;
                i += special.size();
                replaced = true;
                break;
            }
        }
        if (!replaced) escaped += text[i++];
    }
    return escaped;
}

std::string LatexCell(const Cell& cell) {
    const std::string text = EscapeLatex(cell.text);
    return cell.best ? "\\textbf{" + text + "}" : text;
}

template <typename Items, typename TextOf>
std::string LatexLine(const Items& items, TextOf text_of) {
    std::string line;
    for (size_t i = 0; i < items.size(); ++i) line += (i ? " & " : "") + text_of(items[i]);
    return line + " \\\\\n";
}

}  // namespace

std::string LatexReporter::Render(const Table& table) const {
    CheckTable(table);
    std::string spec;
    for (const Column& column : table.columns) spec += column.numeric ? "r" : "l";
    std::string out = "% " + EscapeLatex(table.title) + " (needs \\usepackage{booktabs})\n";
    out += "\\begin{table}[t]\n\\centering\n";
    out += "\\caption{" + EscapeLatex(table.title) + "}\n";
    out += "\\label{tab:" + table.id + "}\n";
    out += "\\begin{tabular}{" + spec + "}\n\\toprule\n";
    out += LatexLine(table.columns, [](const Column& c) { return EscapeLatex(c.header); });
    out += "\\midrule\n";
    for (const Row& row : table.rows) out += LatexLine(row.cells, LatexCell);
    out += "\\bottomrule\n\\end{tabular}\n";
    if (!table.notes.empty()) {
        out += "\n\\smallskip\n{\\footnotesize\n";
        for (const std::string& note : table.notes) out += EscapeLatex(note) + "\\par\n";
        out += "}\n";
    }
    return out + "\\end{table}\n";
}

}  // namespace rgbdbench::harness
