#include "harness/dataset/BoxFile.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "harness/common/Error.h"

namespace rgbdbench::harness {

namespace {

bool IsSeparator(char c) { return c == ',' || c == '\t' || c == ' ' || c == ';'; }

bool IsBlank(const std::string& line) {
    for (char c : line)
        if (!IsSeparator(c) && c != '\r' && c != '\n') return false;
    return true;
}

// Fields are separated by commas, tabs or semicolons (spaces around them trimmed); a line with
// none of those is split on runs of spaces. A trailing separator is allowed.
std::vector<std::string> SplitFields(const std::string& raw) {
    std::string line = raw.substr(0, raw.find_first_of("\r\n"));
    std::vector<std::string> fields;
    const bool delimited = line.find_first_of(",\t;") != std::string::npos;
    std::string current;
    auto flush = [&] {
        const size_t b = current.find_first_not_of(' ');
        const size_t e = current.find_last_not_of(' ');
        fields.push_back(b == std::string::npos ? "" : current.substr(b, e - b + 1));
        current.clear();
    };
    for (char c : line) {
        const bool separator = delimited ? (c == ',' || c == '\t' || c == ';') : c == ' ';
        if (!separator) current += c;
        else if (delimited || !current.empty()) flush();
    }
    if (!current.empty()) flush();
    while (!fields.empty() && fields.back().empty()) fields.pop_back();  // trailing separator
    return fields;
}

double ParseNumber(const std::string& field, const std::string& where, int column) {
    if (field.empty()) throw Error(where + ": column " + std::to_string(column) + " is empty");
    const char* begin = field.c_str();
    char* end = nullptr;
    errno = 0;
    const double value = std::strtod(begin, &end);
    if (end == begin || *end != '\0' || errno == ERANGE)
        throw Error(where + ": column " + std::to_string(column) + " is not a number: '" + field +
                    "'");
    return value;
}

}  // namespace

metrics::MaybeBox ParseBoxLine(const std::string& line, const BoxFileOptions& options,
                               const std::string& where) {
    const std::vector<std::string> fields = SplitFields(line);
    if (fields.size() < 4)
        throw Error(where + ": expected 4 numbers (" +
                    std::string(options.format == BoxFormat::kXYWH ? "x,y,w,h" : "x1,y1,x2,y2") +
                    "), found " + std::to_string(fields.size()) + " in '" + line + "'");
    if (fields.size() > 4 && !options.allow_extra_columns)
        throw Error(where + ": expected 4 numbers, found " + std::to_string(fields.size()));
    double v[4];
    int nan_count = 0;
    for (int i = 0; i < 4; ++i) {
        v[i] = ParseNumber(fields[static_cast<size_t>(i)], where, i + 1);
        if (std::isnan(v[i])) ++nan_count;
        else if (!std::isfinite(v[i]))
            throw Error(where + ": column " + std::to_string(i + 1) + " is infinite");
        else if (std::fabs(v[i]) > metrics::kMaxBoxCoordinate)
            throw Error(where + ": column " + std::to_string(i + 1) + " is " +
                        fields[static_cast<size_t>(i)] +
                        ", beyond the range of a box coordinate (+-1e9 px)");
    }
    if (nan_count == 4) return std::nullopt;
    if (nan_count > 0) throw Error(where + ": some but not all of the 4 numbers are NaN");
    metrics::Box box;
    if (options.format == BoxFormat::kXYWH) {
        box = {v[0], v[1], v[2], v[3]};
    } else {
        box = {v[0], v[1], v[2] - v[0], v[3] - v[1]};
    }
    if (options.zero_box_is_absent && v[0] == 0 && v[1] == 0 && v[2] == 0 && v[3] == 0)
        return std::nullopt;
    if (box.w < 0 || box.h < 0)
        throw Error(where + ": negative box size (w=" + std::to_string(box.w) +
                    ", h=" + std::to_string(box.h) + ")");
    return box;
}

std::vector<metrics::MaybeBox> ReadBoxText(const std::string& text, const BoxFileOptions& options,
                                           const std::string& where) {
    std::istringstream in(text);
    std::vector<metrics::MaybeBox> boxes;
    std::string line;
    int line_number = 0;
    int blank_run_start = 0;
    while (std::getline(in, line)) {
        ++line_number;
        if (IsBlank(line)) {
            if (blank_run_start == 0) blank_run_start = line_number;
            continue;
        }
        if (blank_run_start != 0)
            throw Error(
                where + ":" + std::to_string(blank_run_start) +
                ": empty line inside the file (every frame needs a line; use NaN,NaN,NaN,NaN "
                "for an absent target)");
        boxes.push_back(ParseBoxLine(line, options, where + ":" + std::to_string(line_number)));
    }
    if (boxes.empty()) throw Error(where + ": no boxes in file");
    return boxes;
}

std::vector<metrics::MaybeBox> ReadBoxFile(const std::filesystem::path& path,
                                           const BoxFileOptions& options) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(path.string() + ": cannot open box file");
    std::ostringstream text;
    text << in.rdbuf();
    return ReadBoxText(text.str(), options, path.string());
}

}  // namespace rgbdbench::harness
