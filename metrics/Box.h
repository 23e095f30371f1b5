// Boxes as the metrics see them: continuous x, y, w, h (0-based top-left), or absent.
#pragma once

#include <optional>

namespace rgbdbench::metrics {

// Invariant: w >= 0 and h >= 0 for a box that came from a valid source; zero-area boxes are
// allowed and overlap nothing.
struct Box {
    double x = 0, y = 0, w = 0, h = 0;
};

// A per-frame box that may be absent (target not visible in ground truth, or the tracker
// reports the target absent).
using MaybeBox = std::optional<Box>;

// The size of a sequence's images in pixels; 0 x 0 when not known.
struct ImageSize {
    int width = 0, height = 0;
    bool Known() const { return width > 0 && height > 0; }
};

// How pixel boxes are turned into areas (docs/metrics.md, "Boxes and overlap").
enum class PixelConvention {
    kContinuous,  // x2 = x + w (PTB, GOT-10k, VOT)
    kInclusive,   // x2 = x + w - 1, intersection + 1 (OTB MATLAB, pytracking)
};

// Note on the conventions: for boxes given as x, y, w, h the two conventions give the same IoU
// and the same centre error (the -1 of x2 and the +1 of the intersection cancel, and both
// centres move by the same -1/2). They differ where corners become sizes: the PTB submission
// format x1, y1, x2, y2 means w = x2 - x1 (continuous) or w = x2 - x1 + 1 (inclusive). Use
// BoxFromCorners for that conversion.

// True when the frame has a box whose four numbers are all finite. A box holding NaN or an
// infinity (as read from a "NaN,NaN,NaN,NaN" row) is absent, exactly like std::nullopt.
// Zero-area and negative-size boxes are present; they overlap nothing.
bool IsPresent(const MaybeBox& box);

// The largest magnitude of a box coordinate or size the metrics accept, in pixels. Far beyond
// any image, and small enough that areas, unions and centre distances of such boxes stay finite
// (1.7e308 would make x + w infinite and the overlap NaN). Readers of box files, result files
// and tracker output refuse boxes beyond it, and the evaluation checks its input against it.
constexpr double kMaxBoxCoordinate = 1e9;

// True when x, y, w and h are all within [-kMaxBoxCoordinate, kMaxBoxCoordinate] (so finite).
bool IsWithinRange(const Box& box);

// The box with top-left (x1, y1) and bottom-right (x2, y2) corners under `convention`.
Box BoxFromCorners(double x1, double y1, double x2, double y2, PixelConvention convention);

}  // namespace rgbdbench::metrics
