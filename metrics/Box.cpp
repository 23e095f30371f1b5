#include "metrics/Box.h"

#include <cmath>

namespace rgbdbench::metrics {

bool IsPresent(const MaybeBox& box) {
    return box && std::isfinite(box->x) && std::isfinite(box->y) && std::isfinite(box->w) &&
           std::isfinite(box->h);
}

bool IsWithinRange(const Box& box) {
    for (double v : {box.x, box.y, box.w, box.h})
        if (!(std::fabs(v) <= kMaxBoxCoordinate)) return false;
    return true;
}

Box BoxFromCorners(double x1, double y1, double x2, double y2, PixelConvention convention) {
    const double one = convention == PixelConvention::kInclusive ? 1.0 : 0.0;
    return Box{x1, y1, x2 - x1 + one, y2 - y1 + one};
}

}  // namespace rgbdbench::metrics
