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

// How pixel boxes are turned into areas (PROTOCOLS.md, "Boxes and overlap").
enum class PixelConvention {
    kContinuous,  // x2 = x + w (PTB, GOT-10k, VOT)
    kInclusive,   // x2 = x + w - 1, intersection + 1 (OTB MATLAB, pytracking)
};

}  // namespace rgbdbench::metrics
