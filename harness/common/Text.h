// Small text helpers shared by the readers of line-based files.
#pragma once

#include <string>

namespace rgbdbench::harness {

// `text` without leading and trailing spaces, tabs, CR and LF.
inline std::string TrimWhitespace(const std::string& text) {
    const size_t begin = text.find_first_not_of(" \t\r\n");
    if (begin == std::string::npos) return "";
    const size_t end = text.find_last_not_of(" \t\r\n");
    return text.substr(begin, end - begin + 1);
}

}  // namespace rgbdbench::harness
