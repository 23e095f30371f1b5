// The VOT toolkit's region overlap (vot/region/raster.py, calculate_overlap with bounds), for
// axis-aligned rectangles and empty regions: what `vot analysis` computes per frame. Boxes are
// rounded to whole pixels, rasterised inside the image and their pixels counted.
#pragma once

#include "metrics/Box.h"

namespace rgbdbench::metrics {

// The toolkit's overlap of two regions, either of which may be empty (std::nullopt, or a box
// holding NaN: the toolkit's special regions). Exactly as the toolkit:
//  - x, y, w, h are stored as float32 and rounded half to even (np.round); the rectangle
//    covers the pixel columns x .. x + w - 1 and rows y .. y + h - 1;
//  - an empty region has bounds (0, 0, 0, 0) and no pixels;
//  - when the union of the two regions' bounds is degenerate (left >= right or
//    top >= bottom) the overlap is 1 ("two empty regions are identical"): so two empty
//    regions give 1, and so does a one-pixel-wide box at x = 0 against an empty region;
//  - the union is clipped to the image (0 .. width - 1, 0 .. height - 1); when that leaves a
//    degenerate area the overlap is 0;
//  - otherwise intersection / union of the pixels inside the clipped area (0 if no pixel).
// Requires image.Known().
double ComputeVotToolkitOverlap(const MaybeBox& a, const MaybeBox& b, ImageSize image);

}  // namespace rgbdbench::metrics
