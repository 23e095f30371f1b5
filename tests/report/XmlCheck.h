// A small XML well-formedness check for the SVG tests: nested, matching tags, quoted
// attributes, no stray '<' or '&' in text. Returns "" when well-formed, else what is wrong.
#pragma once

#include <cctype>
#include <map>
#include <string>
#include <vector>

namespace rgbdbench::harness::report_test {

struct XmlSummary {
    std::string error;                  // "" = well-formed
    std::string root;                   // name of the root element
    std::map<std::string, int> counts;  // elements by name
};

inline bool ValidEntityAt(const std::string& s, size_t i) {
    for (const char* entity : {"&amp;", "&lt;", "&gt;", "&quot;", "&apos;"}) {
        if (s.compare(i, std::char_traits<char>::length(entity), entity) == 0) return true;
    }
    if (s.compare(i, 2, "&#") == 0) {
        const size_t end = s.find(';', i);
        return end != std::string::npos && end > i + 2;
    }
    return false;
}

inline XmlSummary CheckXml(const std::string& s) {
    XmlSummary summary;
    std::vector<std::string> open;
    size_t i = 0;
    if (s.compare(0, 5, "<?xml") == 0) i = s.find("?>") + 2;
    auto fail = [&](const std::string& what) {
        summary.error = what + " at offset " + std::to_string(i);
        return summary;
    };
    while (i < s.size()) {
        if (s[i] != '<') {
            if (s[i] == '&' && !ValidEntityAt(s, i)) return fail("bad entity");
            if (open.empty() && !std::isspace(static_cast<unsigned char>(s[i]))) {
                return fail("text outside the root");
            }
            ++i;
            continue;
        }
        const bool closing = s.compare(i, 2, "</") == 0;
        size_t j = i + (closing ? 2 : 1);
        const size_t name_start = j;
        while (j < s.size() && (std::isalnum(static_cast<unsigned char>(s[j])) || s[j] == '-' ||
                                s[j] == ':' || s[j] == '_')) {
            ++j;
        }
        const std::string name = s.substr(name_start, j - name_start);
        if (name.empty()) return fail("tag without a name");
        if (closing) {
            if (open.empty() || open.back() != name) return fail("unmatched </" + name + ">");
            open.pop_back();
            if (j >= s.size() || s[j] != '>') return fail("bad closing tag");
            i = j + 1;
            continue;
        }
        // Attributes: name="value" pairs.
        while (true) {
            while (j < s.size() && std::isspace(static_cast<unsigned char>(s[j]))) ++j;
            if (j >= s.size()) return fail("unterminated tag <" + name);
            if (s[j] == '>' || s.compare(j, 2, "/>") == 0) break;
            const size_t equals = s.find('=', j);
            if (equals == std::string::npos || equals + 1 >= s.size() || s[equals + 1] != '"') {
                return fail("unquoted attribute in <" + name + ">");
            }
            const size_t end = s.find('"', equals + 2);
            if (end == std::string::npos) return fail("unterminated attribute");
            for (size_t k = equals + 2; k < end; ++k) {
                if (s[k] == '<' || (s[k] == '&' && !ValidEntityAt(s, k))) {
                    return fail("bad character in attribute");
                }
            }
            j = end + 1;
        }
        if (open.empty()) {
            if (!summary.root.empty()) return fail("second root element");
            summary.root = name;
        }
        ++summary.counts[name];
        if (s[j] == '>') {
            open.push_back(name);
            i = j + 1;
        } else {
            i = j + 2;
        }
    }
    if (!open.empty()) return fail("unclosed <" + open.back() + ">");
    if (summary.root.empty()) return fail("no root element");
    return summary;
}

}  // namespace rgbdbench::harness::report_test
