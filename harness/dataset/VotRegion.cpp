#include "harness/dataset/VotRegion.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>
#include <vector>

#include "harness/common/Error.h"
#include "harness/common/Text.h"

namespace rgbdbench::harness {

namespace {

// The largest mask value and mask size, 10^12: far beyond any image, and small enough that
// width * height and the runs' sum (checked against it before it grows) fit in long long.
constexpr long long kMaskLimit = 1000000000000LL;

std::vector<std::string> SplitValues(const std::string& text) {
    std::vector<std::string> fields;
    if (text.find(',') != std::string::npos) {
        std::string field;
        std::istringstream in(text);
        while (std::getline(in, field, ',')) fields.push_back(TrimWhitespace(field));
        if (!text.empty() && text.back() == ',') fields.push_back("");
    } else {
        std::istringstream in(text);
        std::string field;
        while (in >> field) fields.push_back(field);
    }
    return fields;
}

double ParseValue(const std::string& field, const std::string& where, size_t column) {
    const std::string label = where + ": value " + std::to_string(column + 1);
    if (field.empty()) throw Error(label + " is empty");
    errno = 0;
    char* end = nullptr;
    const double value = std::strtod(field.c_str(), &end);
    if (end == field.c_str() || *end != '\0' || errno == ERANGE)
        throw Error(label + " is not a number: '" + field + "'");
    if (std::isinf(value)) throw Error(label + " is infinite");
    return value;
}

long long ParseMaskInteger(const std::string& field, const std::string& where, size_t column) {
    const double value = ParseValue(field, where, column);
    if (std::isnan(value) || value != std::floor(value) ||
        std::fabs(value) > static_cast<double>(kMaskLimit))
        throw Error(where + ": mask value " + std::to_string(column + 1) + " is not an integer: '" +
                    field + "'");
    return static_cast<long long>(value);
}

// "mx0,y0,w,h,runs...".
metrics::MaybeBox MaskBounds(const std::string& text, const std::string& where) {
    const std::vector<std::string> fields = SplitValues(text);
    if (fields.size() < 4)
        throw Error(where + ": a mask needs x0, y0, width, height and run lengths, found " +
                    std::to_string(fields.size()) + " values");
    std::vector<long long> v;
    for (size_t i = 0; i < fields.size(); ++i) v.push_back(ParseMaskInteger(fields[i], where, i));
    return VotMaskBounds(v[0], v[1], v[2], v[3], std::vector<long long>(v.begin() + 4, v.end()),
                         where);
}

}  // namespace

VotRegion ParseVotRegion(const std::string& line, const std::string& where) {
    const std::string text = TrimWhitespace(line);
    if (text.empty())
        throw Error(where + ": empty line (every frame needs a region; write 0 or "
                            "nan,nan,nan,nan for none)");
    VotRegion region;
    if (text[0] == 'm') {
        region.kind = VotRegion::Kind::kMask;
        region.box = MaskBounds(text.substr(1), where);
        return region;
    }
    const std::vector<std::string> fields = SplitValues(text);
    std::vector<double> v;
    bool any_nan = false;
    for (size_t i = 0; i < fields.size(); ++i) {
        v.push_back(ParseValue(fields[i], where, i));
        any_nan = any_nan || std::isnan(v.back());
    }
    if (v.size() == 1) {
        if (any_nan || v[0] != std::floor(v[0]))
            throw Error(where + ": a single value must be a special code (0, 1, 2), found '" +
                        fields[0] + "'");
        region.kind = VotRegion::Kind::kSpecial;
        region.code = static_cast<int>(v[0]);
        return region;
    }
    if (v.size() == 2) throw Error(where + ": a point (2 values) is not a region");
    if (v.size() == 4) {
        region.kind = VotRegion::Kind::kRectangle;
        if (!any_nan && v[2] > 0 && v[3] > 0) region.box = metrics::Box{v[0], v[1], v[2], v[3]};
        return region;
    }
    if (v.size() % 2 != 0)
        throw Error(where + ": " + std::to_string(v.size()) +
                    " values: expected 4 (x,y,w,h) or an even number of polygon coordinates");
    region.kind = VotRegion::Kind::kPolygon;
    region.box = VotPolygonBounds(v);
    return region;
}

metrics::MaybeBox VotMaskBounds(long long x0, long long y0, long long width, long long height,
                                const std::vector<long long>& runs, const std::string& where) {
    if (width < 0 || height < 0) throw Error(where + ": mask width and height must be >= 0");
    if (width > 0 && height > kMaskLimit / width)
        throw Error(where + ": a " + std::to_string(width) + "x" + std::to_string(height) +
                    " mask is too large (more than 10^12 pixels)");
    const long long pixels = width * height;
    long long position = 0;
    long long left = std::numeric_limits<long long>::max(), right = -1;
    long long top = std::numeric_limits<long long>::max(), bottom = -1;
    for (size_t i = 0; i < runs.size(); ++i) {
        const long long run = runs[i];
        if (run < 0) throw Error(where + ": mask run " + std::to_string(i + 1) + " is negative");
        if (run > pixels - position)  // position <= pixels: no overflow, whatever run is
            throw Error(where + ": mask runs cover more than its " + std::to_string(width) + "x" +
                        std::to_string(height) + " pixels");
        if (i % 2 == 1 && run > 0) {  // odd runs are set pixels
            const long long first = position, last = position + run - 1;
            const long long first_row = first / width, last_row = last / width;
            top = std::min(top, first_row);
            bottom = std::max(bottom, last_row);
            if (first_row == last_row) {
                left = std::min(left, first % width);
                right = std::max(right, last % width);
            } else {  // the run wraps: it covers the last column and the first
                left = 0;
                right = width - 1;
            }
        }
        position += run;
    }
    if (bottom < 0) return std::nullopt;
    return metrics::Box{static_cast<double>(x0 + left), static_cast<double>(y0 + top),
                        static_cast<double>(right - left + 1),
                        static_cast<double>(bottom - top + 1)};
}

metrics::MaybeBox VotPolygonBounds(const std::vector<double>& v) {
    if (v.size() < 2) return std::nullopt;
    double min_x = v[0], max_x = v[0], min_y = v[1], max_y = v[1];
    for (size_t i = 0; i + 1 < v.size(); i += 2) {
        if (std::isnan(v[i]) || std::isnan(v[i + 1])) return std::nullopt;
        min_x = std::min(min_x, v[i]);
        max_x = std::max(max_x, v[i]);
        min_y = std::min(min_y, v[i + 1]);
        max_y = std::max(max_y, v[i + 1]);
    }
    if (!(max_x > min_x && max_y > min_y)) return std::nullopt;
    return metrics::Box{min_x, min_y, max_x - min_x, max_y - min_y};
}

std::string FormatVotRectangle(const metrics::MaybeBox& box) {
    if (!metrics::IsPresent(box)) return "nan,nan,nan,nan";
    std::string out;
    for (double value : {box->x, box->y, box->w, box->h}) {
        char text[32];
        // The shortest text that reads back as the same double.
        const auto written = std::to_chars(text, text + sizeof text, value);
        if (!out.empty()) out += ",";
        out.append(text, written.ptr);
    }
    return out;
}

}  // namespace rgbdbench::harness
