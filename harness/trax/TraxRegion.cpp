#include "harness/trax/TraxRegion.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>

#include "harness/trax/TraxMessage.h"

namespace rgbdbench::trax {

namespace {

std::string Quote(const std::string& text) {
    return "'" + (text.size() > 80 ? text.substr(0, 80) + "..." : text) + "'";
}

double ParseNumber(const std::string& token, const std::string& text) {
    std::string t = token;
    while (!t.empty() && t.front() == ' ') t.erase(t.begin());
    while (!t.empty() && t.back() == ' ') t.pop_back();
    std::string lower = t;
    for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (lower == "nan" || lower == "-nan" || lower == "+nan") return std::nan("");
    double value = 0;
    const char* begin = t.data();
    if (!t.empty() && t.front() == '+') ++begin;
    const auto [end, error] = std::from_chars(begin, t.data() + t.size(), value);
    if (t.empty() || error != std::errc() || end != t.data() + t.size())
        throw TraxProtocolError("region " + Quote(text) + ": " + Quote(token) + " is not a number");
    return value;
}

std::vector<double> ParseNumbers(const std::string& body, const std::string& text) {
    std::vector<double> numbers;
    size_t start = 0;
    while (true) {
        const size_t comma = body.find(',', start);
        numbers.push_back(ParseNumber(body.substr(start, comma - start), text));
        if (comma == std::string::npos) break;
        start = comma + 1;
    }
    return numbers;
}

int WholeNumber(double value, const std::string& what, const std::string& text) {
    if (!(std::floor(value) == value) || std::fabs(value) > 1e9)
        throw TraxProtocolError("region " + Quote(text) + ": " + what + " must be a whole number");
    return static_cast<int>(value);
}

}  // namespace

std::string ExactNumber(double value) {
    if (std::isnan(value)) return "nan";
    char text[64];
    const auto written = std::to_chars(text, text + sizeof text, value);
    return std::string(text, written.ptr);
}

std::optional<TraxBox> TraxRegion::Bounds() const {
    TraxBox box;
    switch (kind) {
        case TraxRegionKind::kEmpty:
        case TraxRegionKind::kSpecial: return std::nullopt;
        case TraxRegionKind::kRectangle: box = {values[0], values[1], values[2], values[3]}; break;
        case TraxRegionKind::kPolygon: {
            double x0 = values[0], x1 = values[0], y0 = values[1], y1 = values[1];
            for (size_t i = 0; i + 1 < values.size(); i += 2) {
                x0 = std::min(x0, values[i]);
                x1 = std::max(x1, values[i]);
                y0 = std::min(y0, values[i + 1]);
                y1 = std::max(y1, values[i + 1]);
            }
            box = {x0, y0, x1 - x0, y1 - y0};
            break;
        }
        case TraxRegionKind::kMask: {
            int x0 = mask_width, x1 = -1, y0 = mask_height, y1 = -1;
            for (int y = 0; y < mask_height; ++y)
                for (int x = 0; x < mask_width; ++x)
                    if (mask[static_cast<size_t>(y) * mask_width + x]) {
                        x0 = std::min(x0, x);
                        x1 = std::max(x1, x);
                        y0 = std::min(y0, y);
                        y1 = std::max(y1, y);
                    }
            if (x1 < 0) return std::nullopt;
            box = {static_cast<double>(mask_x + x0), static_cast<double>(mask_y + y0),
                   static_cast<double>(x1 - x0 + 1), static_cast<double>(y1 - y0 + 1)};
            break;
        }
    }
    if (!(box.w > 0) || !(box.h > 0) || !std::isfinite(box.x) || !std::isfinite(box.y) ||
        !std::isfinite(box.w) || !std::isfinite(box.h))
        return std::nullopt;
    return box;
}

TraxRegion ParseTraxRegion(const std::string& text) {
    TraxRegion region;
    if (text.empty()) return region;  // no region
    std::string body = text;
    std::optional<TraxRegionKind> prefixed;
    const size_t colon = text.find(':');
    if (colon != std::string::npos) {
        const std::string scheme = text.substr(0, colon);
        if (scheme == "rect" || scheme == "rectangle") prefixed = TraxRegionKind::kRectangle;
        else if (scheme == "poly" || scheme == "polygon") prefixed = TraxRegionKind::kPolygon;
        else if (scheme == "mask") prefixed = TraxRegionKind::kMask;
        else if (scheme == "special") prefixed = TraxRegionKind::kSpecial;
        else
            throw TraxProtocolError("region " + Quote(text) + ": unknown region type '" + scheme +
                                    "' (rect, poly, mask, special)");
        body = text.substr(colon + 1);
    }
    const std::vector<double> numbers = ParseNumbers(body, text);
    if (std::any_of(numbers.begin(), numbers.end(), [](double v) { return std::isnan(v); })) {
        region.kind = TraxRegionKind::kSpecial;  // the reference library's reading of NaNs
        return region;
    }
    const size_t n = numbers.size();
    TraxRegionKind kind;
    if (prefixed) kind = *prefixed;
    else if (n == 1) kind = TraxRegionKind::kSpecial;
    else if (n == 4) kind = TraxRegionKind::kRectangle;
    else if (n >= 6 && n % 2 == 0) kind = TraxRegionKind::kPolygon;
    else
        throw TraxProtocolError("region " + Quote(text) + ": " + std::to_string(n) +
                                " numbers fit no region format (1 special, 4 rectangle, an even "
                                "count >= 6 polygon)");
    region.kind = kind;
    switch (kind) {
        case TraxRegionKind::kSpecial:
            if (n != 1)
                throw TraxProtocolError("region " + Quote(text) +
                                        ": a special region is one number");
            region.special_code = WholeNumber(numbers[0], "a special code", text);
            break;
        case TraxRegionKind::kRectangle:
            if (n != 4)
                throw TraxProtocolError("region " + Quote(text) + ": a rectangle is 4 numbers");
            region.values = numbers;
            break;
        case TraxRegionKind::kPolygon:
            if (n < 6 || n % 2 != 0)
                throw TraxProtocolError("region " + Quote(text) +
                                        ": a polygon is an even count of at least 6 numbers");
            region.values = numbers;
            break;
        case TraxRegionKind::kMask: {
            if (n < 4)
                throw TraxProtocolError("region " + Quote(text) + ": a mask starts with x,y,w,h");
            region.mask_x = WholeNumber(numbers[0], "the mask's x", text);
            region.mask_y = WholeNumber(numbers[1], "the mask's y", text);
            region.mask_width = WholeNumber(numbers[2], "the mask's width", text);
            region.mask_height = WholeNumber(numbers[3], "the mask's height", text);
            if (region.mask_width < 0 || region.mask_height < 0 ||
                static_cast<long long>(region.mask_width) * region.mask_height > (1LL << 28))
                throw TraxProtocolError("region " + Quote(text) + ": mask size out of range");
            const size_t length = static_cast<size_t>(region.mask_width) * region.mask_height;
            region.mask.assign(length, 0);
            size_t position = 0;
            uint8_t value = 0;
            for (size_t i = 4; i < n; ++i, value = !value) {
                const int run = WholeNumber(numbers[i], "a run length", text);
                if (run < 0 || position + static_cast<size_t>(run) > length)
                    throw TraxProtocolError("region " + Quote(text) +
                                            ": the run lengths overflow the mask");
                std::fill_n(region.mask.begin() + static_cast<long>(position), run, value);
                position += static_cast<size_t>(run);
            }
            break;
        }
        case TraxRegionKind::kEmpty: break;
    }
    return region;
}

std::string FormatTraxRegion(const TraxRegion& region) {
    std::string out;
    switch (region.kind) {
        case TraxRegionKind::kEmpty: return "";
        case TraxRegionKind::kSpecial: return std::to_string(region.special_code);
        case TraxRegionKind::kRectangle:
        case TraxRegionKind::kPolygon:
            for (size_t i = 0; i < region.values.size(); ++i)
                out += (i ? "," : "") + ExactNumber(region.values[i]);
            return out;
        case TraxRegionKind::kMask: {
            out = "mask:" + std::to_string(region.mask_x) + "," + std::to_string(region.mask_y) +
                  "," + std::to_string(region.mask_width) + "," +
                  std::to_string(region.mask_height);
            uint8_t value = 0;
            size_t run = 0;
            for (uint8_t pixel : region.mask) {
                if ((pixel != 0) == (value != 0)) {
                    ++run;
                    continue;
                }
                out += "," + std::to_string(run);
                run = 1;
                value = !value;
            }
            if (value) out += "," + std::to_string(run);  // a trailing run of zeros is implied
            return out;
        }
    }
    return out;
}

TraxRegion RectangleRegion(const TraxBox& box) {
    TraxRegion region;
    region.kind = TraxRegionKind::kRectangle;
    region.values = {box.x, box.y, box.w, box.h};
    return region;
}

TraxRegion PolygonRegion(const TraxBox& box) {
    TraxRegion region;
    region.kind = TraxRegionKind::kPolygon;
    region.values = {box.x,         box.y,         box.x + box.w, box.y,
                     box.x + box.w, box.y + box.h, box.x,         box.y + box.h};
    return region;
}

TraxRegion MaskRegion(const TraxBox& box) {
    TraxRegion region;
    region.kind = TraxRegionKind::kMask;
    // Pixel (i, j) is inside when its centre (i + 0.5, j + 0.5) is.
    const int x0 = static_cast<int>(std::ceil(box.x - 0.5));
    const int y0 = static_cast<int>(std::ceil(box.y - 0.5));
    const int x1 = static_cast<int>(std::ceil(box.x + box.w - 0.5));  // exclusive
    const int y1 = static_cast<int>(std::ceil(box.y + box.h - 0.5));
    region.mask_x = x0;
    region.mask_y = y0;
    region.mask_width = std::max(0, x1 - x0);
    region.mask_height = std::max(0, y1 - y0);
    region.mask.assign(static_cast<size_t>(region.mask_width) * region.mask_height, 1);
    return region;
}

std::vector<TraxRegionKind> ParseTraxRegionFormats(const std::string& list) {
    std::vector<TraxRegionKind> kinds;
    std::string item;
    for (size_t i = 0; i <= list.size(); ++i) {
        if (i < list.size() && list[i] != ';' && list[i] != ',' && list[i] != ' ') {
            item += list[i];
            continue;
        }
        if (item.empty()) continue;
        if (item == "rectangle") kinds.push_back(TraxRegionKind::kRectangle);
        else if (item == "polygon") kinds.push_back(TraxRegionKind::kPolygon);
        else if (item == "mask") kinds.push_back(TraxRegionKind::kMask);
        else
            throw TraxProtocolError("unknown region format '" + item +
                                    "' in trax.region (rectangle, polygon, mask)");
        item.clear();
    }
    return kinds;
}

const char* TraxRegionKindName(TraxRegionKind kind) {
    switch (kind) {
        case TraxRegionKind::kEmpty: return "empty";
        case TraxRegionKind::kSpecial: return "special";
        case TraxRegionKind::kRectangle: return "rectangle";
        case TraxRegionKind::kPolygon: return "polygon";
        case TraxRegionKind::kMask: return "mask";
    }
    return "?";
}

}  // namespace rgbdbench::trax
