// TraX regions: the text of a region argument (docs/protocol.rst, "Region formats", and the
// reference library's region.c). A rectangle is "x,y,w,h"; a polygon an even count of at
// least six numbers "x1,y1,x2,y2,..."; a mask "mask:x,y,w,h,<run lengths>" (runs alternate
// zeros and ones, zeros first, row by row within the w x h box at x,y); a single number is a
// "special" code (no region, e.g. a failure); an empty text or any NaN means no region.
// rgbdbench works in axis-aligned boxes: every region becomes its bounds, and a region with no
// area is "no box" (the target reported absent).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace rgbdbench::trax {

// Formats a tracker says it accepts (hello's trax.region), or a region's own kind.
enum class TraxRegionKind { kEmpty, kSpecial, kRectangle, kPolygon, kMask };

struct TraxBox {
    double x = 0, y = 0, w = 0, h = 0;
};

struct TraxRegion {
    TraxRegionKind kind = TraxRegionKind::kEmpty;
    int special_code = 0;
    std::vector<double> values;  // rectangle: x, y, w, h; polygon: x1, y1, x2, y2, ...
    // Mask: the box it covers and its w * h pixels (row-major, 0 or 1).
    int mask_x = 0, mask_y = 0, mask_width = 0, mask_height = 0;
    std::vector<uint8_t> mask;

    // The axis-aligned bounds; nullopt for an empty or special region and for bounds without
    // area (a zero-size rectangle, a mask without foreground).
    std::optional<TraxBox> Bounds() const;
};

// Throws TraxProtocolError naming the text for something that is none of the above (a count
// of numbers that fits no format, a token that is not a number, a mask whose run lengths
// overflow it or are negative).
TraxRegion ParseTraxRegion(const std::string& text);

// The region as text, numbers in their shortest exact decimal form (a double read back
// equals the one written, so a box crosses the protocol unchanged).
std::string FormatTraxRegion(const TraxRegion& region);

TraxRegion RectangleRegion(const TraxBox& box);
// The box's four corners, clockwise from the top-left.
TraxRegion PolygonRegion(const TraxBox& box);
// The pixels whose centres lie inside the box.
TraxRegion MaskRegion(const TraxBox& box);

// A hello's "rectangle;polygon;" list (';' or ',' separated; empty entries skipped). Throws
// TraxProtocolError naming an unknown format.
std::vector<TraxRegionKind> ParseTraxRegionFormats(const std::string& list);
const char* TraxRegionKindName(TraxRegionKind kind);

// The shortest decimal text that reads back as exactly value ("0.1", "12", "nan").
std::string ExactNumber(double value);

}  // namespace rgbdbench::trax
