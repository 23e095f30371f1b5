// One line of a VOT region file: ground truth (groundtruth.txt) and tracker results
// (<seq>_001.txt), in the VOT toolkit's text format (vot/region/io.py, parse_region):
//   "1"                 a special code (0 unknown, 1 initialisation, 2 failure): no region
//   "x,y,w,h"           a rectangle
//   "x1,y1,x2,y2,x3,y3,..."  a polygon (3 or more points)
//   "mx0,y0,w,h,r0,r1,..."   a VOT2020 mask: offset, size and run lengths (zeros first)
//   any of those holding "nan"   no region
#pragma once

#include <string>
#include <vector>

#include "metrics/Box.h"

namespace rgbdbench::harness {

struct VotRegion {
    enum class Kind { kSpecial, kRectangle, kPolygon, kMask };
    Kind kind = Kind::kSpecial;
    int code = 0;           // kSpecial only
    metrics::MaybeBox box;  // axis-aligned bounds; nullopt when there is no region
};

// Parses one line (CR/LF and surrounding spaces ignored). Values are separated by commas (or,
// in a line without commas, by spaces or tabs). The box of a region:
//  - rectangle: as written; a special code, or a rectangle/polygon holding NaN: nullopt;
//  - polygon: its bounds (min x, min y, max x - min x, max y - min y), as the toolkit's
//    Rectangle.convert;
//  - mask: the bounds of its set pixels, each pixel a unit square (x0 + left, y0 + top,
//    right - left + 1, bottom - top + 1); no set pixel: nullopt.
// A rectangle with zero or negative width or height is empty (the toolkit's is_empty): nullopt.
// Throws Error prefixed by `where` ("file:line") for an empty line, a non-number, a point, an
// odd number of polygon coordinates, an infinite value, or a mask of more than 10^12 pixels or
// whose runs are negative or overrun its size.
VotRegion ParseVotRegion(const std::string& line, const std::string& where);

// The bounds of a VOT mask's set pixels: a w x h mask at (x0, y0) whose run lengths alternate
// unset and set pixels (unset first, row-major). nullopt when no pixel is set. Throws Error
// prefixed by `where` for a negative size or run, more than 10^12 pixels, or runs covering more
// than w x h pixels.
metrics::MaybeBox VotMaskBounds(long long x0, long long y0, long long width, long long height,
                                const std::vector<long long>& runs, const std::string& where);

// The bounds of a polygon given as x1, y1, x2, y2, ... (the toolkit's Rectangle.convert); nullopt
// when they have no area or a coordinate is NaN.
metrics::MaybeBox VotPolygonBounds(const std::vector<double>& coordinates);

// A box as a VOT rectangle line, "x,y,w,h" each in the shortest form that reads back as the
// same double, or "nan,nan,nan,nan" when absent.
std::string FormatVotRectangle(const metrics::MaybeBox& box);

}  // namespace rgbdbench::harness
