#include "metrics/VotToolkitOverlap.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace rgbdbench::metrics {
namespace {

// Pixel bounds (left, top, right, bottom), inclusive, as the toolkit's _region_bounds.
struct Bounds {
    std::int64_t left = 0, top = 0, right = 0, bottom = 0;
};

// np.round of a float32 value: round half to even (nearbyint under the default rounding mode).
// Values beyond +-1e9 px (no image is that large) are clamped first, so the conversions stay
// defined.
std::int64_t RoundLikeNumpy(double value) {
    const double clamped = std::clamp(value, -1e9, 1e9);
    return static_cast<std::int64_t>(
        std::nearbyint(static_cast<double>(static_cast<float>(clamped))));
}

// A rectangle after the toolkit's rounding: x, y, w, h in whole pixels.
struct Rectangle {
    std::int64_t x, y, w, h;
};

Rectangle Rounded(const Box& box) {
    return {RoundLikeNumpy(box.x), RoundLikeNumpy(box.y), RoundLikeNumpy(box.w),
            RoundLikeNumpy(box.h)};
}

Bounds BoundsOf(const std::optional<Rectangle>& r) {
    if (!r) return {};
    return {r->x, r->y, r->x + r->w - 1, r->y + r->h - 1};
}

// Pixels of the rectangle inside `area` (rasterize_rectangle followed by counting): its
// columns and rows clipped to the area. Returns the clipped bounds, or nullopt when none.
std::optional<Bounds> PixelsInside(const std::optional<Rectangle>& r, const Bounds& area) {
    if (!r) return std::nullopt;
    const std::int64_t right = r->x + r->w - 1, bottom = r->y + r->h - 1;
    if (r->x > area.right || right < area.left || r->y > area.bottom || bottom < area.top)
        return std::nullopt;
    Bounds clipped{std::max(r->x, area.left), std::max(r->y, area.top), std::min(right, area.right),
                   std::min(bottom, area.bottom)};
    if (clipped.right < clipped.left || clipped.bottom < clipped.top) return std::nullopt;
    return clipped;
}

std::int64_t PixelCount(const std::optional<Bounds>& b) {
    return b ? (b->right - b->left + 1) * (b->bottom - b->top + 1) : 0;
}

}  // namespace

double ComputeVotToolkitOverlap(const MaybeBox& a, const MaybeBox& b, ImageSize image) {
    const std::optional<Rectangle> ra =
        IsPresent(a) ? std::optional<Rectangle>(Rounded(*a)) : std::nullopt;
    const std::optional<Rectangle> rb =
        IsPresent(b) ? std::optional<Rectangle>(Rounded(*b)) : std::nullopt;
    const Bounds ba = BoundsOf(ra), bb = BoundsOf(rb);
    const Bounds united{std::min(ba.left, bb.left), std::min(ba.top, bb.top),
                        std::max(ba.right, bb.right), std::max(ba.bottom, bb.bottom)};
    if (united.left >= united.right || united.top >= united.bottom) return 1.0;
    const Bounds area{std::max<std::int64_t>(0, united.left), std::max<std::int64_t>(0, united.top),
                      std::min<std::int64_t>(image.width - 1, united.right),
                      std::min<std::int64_t>(image.height - 1, united.bottom)};
    if (area.left >= area.right || area.top >= area.bottom) return 0.0;

    const std::optional<Bounds> pa = PixelsInside(ra, area), pb = PixelsInside(rb, area);
    std::int64_t intersection = 0;
    if (pa && pb) {
        const std::int64_t w = std::min(pa->right, pb->right) - std::max(pa->left, pb->left) + 1;
        const std::int64_t h = std::min(pa->bottom, pb->bottom) - std::max(pa->top, pb->top) + 1;
        if (w > 0 && h > 0) intersection = w * h;
    }
    const std::int64_t united_pixels = PixelCount(pa) + PixelCount(pb) - intersection;
    return united_pixels > 0
               ? static_cast<double>(intersection) / static_cast<double>(united_pixels)
               : 0.0;
}

}  // namespace rgbdbench::metrics
