#include "Fhog.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace rgbdbench::otr {

namespace {

// atan2(y, x) in [0, 2 pi) to within 2e-5 rad (a degree-9 odd polynomial for atan on [0, 1],
// Abramowitz & Stegun 4.4.49), several times cheaper than std::atan2; one orientation bin is
// 2 pi / 18 = 0.35 rad wide.
inline float FastAngle(float y, float x) {
    const float ax = std::abs(x), ay = std::abs(y);
    const float lo = std::min(ax, ay), hi = std::max(ax, ay);
    // Branch-free (selects, no division by zero: lo = 0 where hi = 0), so that a row of
    // pixels is computed in vector registers.
    const float z = lo / (hi > 0 ? hi : 1.0f), z2 = z * z;
    float a = z * (0.9998660f +
                   z2 * (-0.3302995f + z2 * (0.1801410f + z2 * (-0.0851330f + z2 * 0.0208351f))));
    a = ay > ax ? 1.57079633f - a : a;
    a = x < 0 ? 3.14159265f - a : a;
    a = y < 0 ? 6.28318531f - a : a;
    return a >= 6.28318531f ? 0.0f : a;
}

// magnitude = sqrt(gx^2 + gy^2) and bin = FastAngle(gy, gx) * bins_per_rad over n pixels; with
// SSE2, four pixels at a time by the same operations in the same order (the same results).
void MagnitudeAndBin(const float* gx, const float* gy, int n, float bins_per_rad, float* magnitude,
                     float* bin) {
    int x = 0;
#if defined(__SSE2__)
    const __m128 sign = _mm_set1_ps(-0.0f), zero = _mm_setzero_ps(), one = _mm_set1_ps(1.0f);
    const __m128 c0 = _mm_set1_ps(0.9998660f), c1 = _mm_set1_ps(-0.3302995f),
                 c2 = _mm_set1_ps(0.1801410f), c3 = _mm_set1_ps(-0.0851330f),
                 c4 = _mm_set1_ps(0.0208351f);
    const __m128 half_pi = _mm_set1_ps(1.57079633f), pi = _mm_set1_ps(3.14159265f),
                 two_pi = _mm_set1_ps(6.28318531f), scale = _mm_set1_ps(bins_per_rad);
    auto select = [](__m128 mask, __m128 a, __m128 b) {  // mask ? a : b
        return _mm_or_ps(_mm_and_ps(mask, a), _mm_andnot_ps(mask, b));
    };
    for (; x + 4 <= n; x += 4) {
        const __m128 vx = _mm_loadu_ps(gx + x), vy = _mm_loadu_ps(gy + x);
        _mm_storeu_ps(magnitude + x,
                      _mm_sqrt_ps(_mm_add_ps(_mm_mul_ps(vx, vx), _mm_mul_ps(vy, vy))));
        const __m128 ax = _mm_andnot_ps(sign, vx), ay = _mm_andnot_ps(sign, vy);
        const __m128 lo = _mm_min_ps(ay, ax), hi = _mm_max_ps(ay, ax);  // std::min / max
        const __m128 z = _mm_div_ps(lo, select(_mm_cmpgt_ps(hi, zero), hi, one));
        const __m128 z2 = _mm_mul_ps(z, z);
        __m128 p = _mm_add_ps(c3, _mm_mul_ps(z2, c4));
        p = _mm_add_ps(c2, _mm_mul_ps(z2, p));
        p = _mm_add_ps(c1, _mm_mul_ps(z2, p));
        p = _mm_add_ps(c0, _mm_mul_ps(z2, p));
        __m128 a = _mm_mul_ps(z, p);
        a = select(_mm_cmpgt_ps(ay, ax), _mm_sub_ps(half_pi, a), a);
        a = select(_mm_cmplt_ps(vx, zero), _mm_sub_ps(pi, a), a);
        a = select(_mm_cmplt_ps(vy, zero), _mm_sub_ps(two_pi, a), a);
        a = _mm_andnot_ps(_mm_cmpge_ps(a, two_pi), a);
        _mm_storeu_ps(bin + x, _mm_mul_ps(a, scale));
    }
#endif
    for (; x < n; ++x) {
        magnitude[x] = std::sqrt(gx[x] * gx[x] + gy[x] * gy[x]);
        bin[x] = FastAngle(gy[x], gx[x]) * bins_per_rad;
    }
}

}  // namespace

std::vector<cv::Mat> ComputeFhog(const cv::Mat& image, const FhogOptions& options) {
    if (image.empty() || image.depth() != CV_8U || (image.channels() != 1 && image.channels() != 3))
        throw std::invalid_argument("ComputeFhog: need a non-empty CV_8UC1 or CV_8UC3 image");
    const int cell = options.cell_px;
    const int bins = options.orientations;
    if (cell < 1 || bins < 2 || bins % 2 != 0)
        throw std::invalid_argument("ComputeFhog: cell_px >= 1 and an even orientations >= 2");
    const int rows = image.rows / cell, cols = image.cols / cell;
    if (rows < 1 || cols < 1) throw std::invalid_argument("ComputeFhog: image smaller than a cell");
    const int ch = image.channels();
    const int half = bins / 2;
    const float kBinPerRad = static_cast<float>(bins / (2.0 * CV_PI));

    // Orientation histograms, bilinear in space and linear in orientation, over the cells with
    // a border of one cell on every side (where the interpolation spills; dropped after).
    const int pcols = cols + 2;
    std::vector<float> padded(static_cast<size_t>(rows + 2) * pcols * bins, 0.0f);
    auto cell_at = [&](int cy, int cx) {
        return &padded[(static_cast<size_t>(cy + 1) * pcols + (cx + 1)) * bins];
    };
    const int h = rows * cell, w = cols * cell;
    // Per column: the cell to its left and its weight in the bilinear interpolation.
    std::vector<int> cell_x(static_cast<size_t>(w));
    std::vector<float> weight_x(static_cast<size_t>(w));
    for (int x = 0; x < w; ++x) {
        const float fx = (x + 0.5f) / cell - 0.5f;
        cell_x[x] = static_cast<int>(std::floor(fx));
        weight_x[x] = fx - cell_x[x];
    }
    // One row at a time, in passes: the strongest channel's gradient (central differences,
    // replicated border; selects, no branches), its magnitude and orientation bin (SSE2,
    // MagnitudeAndBin), then the scatter into the histograms.
    std::vector<float> gx(static_cast<size_t>(w)), gy(static_cast<size_t>(w)),
        magnitude(static_cast<size_t>(w)), bin(static_cast<size_t>(w));
    for (int y = 0; y < h; ++y) {
        const uchar* up = image.ptr<uchar>(std::max(y - 1, 0));
        const uchar* dn = image.ptr<uchar>(std::min(y + 1, image.rows - 1));
        const uchar* row = image.ptr<uchar>(y);
        const float fy = (y + 0.5f) / cell - 0.5f;
        const int iy = static_cast<int>(std::floor(fy));
        const float wy = fy - iy;
        auto gradient = [&](int x, int xl, int xr) {
            float best = -1.0f, bx = 0.0f, by = 0.0f;
            for (int c = 0; c < ch; ++c) {
                const float dx = static_cast<float>(row[xr * ch + c]) - row[xl * ch + c];
                const float dy = static_cast<float>(dn[x * ch + c]) - up[x * ch + c];
                const float m = dx * dx + dy * dy;
                if (m > best) best = m, bx = dx, by = dy;
            }
            gx[x] = bx;
            gy[x] = by;
        };
        gradient(0, 0, std::min(1, image.cols - 1));
        const int interior_end = std::min(w, image.cols - 1);
        if (ch == 3) {
            for (int x = 1; x < interior_end; ++x) {
                const uchar* l = row + (x - 1) * 3;
                const uchar* r = row + (x + 1) * 3;
                const uchar* u = up + x * 3;
                const uchar* d = dn + x * 3;
                const float dx0 = static_cast<float>(r[0]) - l[0],
                            dy0 = static_cast<float>(d[0]) - u[0];
                const float dx1 = static_cast<float>(r[1]) - l[1],
                            dy1 = static_cast<float>(d[1]) - u[1];
                const float dx2 = static_cast<float>(r[2]) - l[2],
                            dy2 = static_cast<float>(d[2]) - u[2];
                const float m0 = dx0 * dx0 + dy0 * dy0, m1 = dx1 * dx1 + dy1 * dy1,
                            m2 = dx2 * dx2 + dy2 * dy2;
                // The first strongest channel, as the generic loop picks it.
                const bool one = m1 > m0;
                const float m01 = one ? m1 : m0;
                const bool two = m2 > m01;
                gx[x] = two ? dx2 : (one ? dx1 : dx0);
                gy[x] = two ? dy2 : (one ? dy1 : dy0);
            }
        } else {
            for (int x = 1; x < interior_end; ++x) gradient(x, x - 1, x + 1);
        }
        for (int x = std::max(1, interior_end); x < w; ++x)
            gradient(x, x - 1, std::min(x + 1, image.cols - 1));
        MagnitudeAndBin(gx.data(), gy.data(), w, kBinPerRad, magnitude.data(), bin.data());
        for (int x = 0; x < w; ++x) {
            const float mag = magnitude[x];
            if (mag == 0.0f) continue;
            const float fb = bin[x];
            // fb is in [0, bins] (bins itself by rounding): truncation is the floor.
            const int whole = static_cast<int>(fb);
            const int b0 = whole >= bins ? whole - bins : whole;
            const int b1 = b0 + 1 == bins ? 0 : b0 + 1;
            const float wb = fb - static_cast<float>(whole);
            const int ix = cell_x[x];
            const float wx = weight_x[x];
            const float w00 = (1 - wy) * (1 - wx), w01 = (1 - wy) * wx, w10 = wy * (1 - wx),
                        w11 = wy * wx;
            float* c00 = cell_at(iy, ix);
            float* c10 = cell_at(iy + 1, ix);
            const float v0 = mag * (1 - wb), v1 = mag * wb;
            c00[b0] += v0 * w00;
            c00[b1] += v1 * w00;
            c00[bins + b0] += v0 * w01;
            c00[bins + b1] += v1 * w01;
            c10[b0] += v0 * w10;
            c10[b1] += v1 * w10;
            c10[bins + b0] += v0 * w11;
            c10[bins + b1] += v1 * w11;
        }
    }

    // Energy of each cell's contrast-insensitive histogram.
    std::vector<float> energy(static_cast<size_t>(rows) * cols, 0.0f);
    for (int y = 0; y < rows; ++y)
        for (int x = 0; x < cols; ++x) {
            const float* hc = cell_at(y, x);
            float e = 0.0f;
            for (int o = 0; o < half; ++o) e += (hc[o] + hc[o + half]) * (hc[o] + hc[o + half]);
            energy[static_cast<size_t>(y) * cols + x] = e;
        }
    auto E = [&](int y, int x) {
        y = std::clamp(y, 0, rows - 1);
        x = std::clamp(x, 0, cols - 1);
        return energy[static_cast<size_t>(y) * cols + x];
    };
    // 1 / norm of every 2x2 block of cells, the block with top-left cell (by, bx) for by in
    // -1 .. rows - 1 and bx in -1 .. cols - 1 (the energy replicated beyond the border).
    const float kEps = 1e-4f;
    const int bcols = cols + 1;
    std::vector<float> inverse_norm(static_cast<size_t>(rows + 1) * bcols);
    for (int by = -1; by < rows; ++by)
        for (int bx = -1; bx < cols; ++bx)
            inverse_norm[static_cast<size_t>(by + 1) * bcols + (bx + 1)] =
                1.0f /
                std::sqrt(E(by, bx) + E(by + 1, bx) + E(by, bx + 1) + E(by + 1, bx + 1) + kEps);

    const bool full = options.insensitive_and_texture;
    std::vector<cv::Mat> out(full ? bins + half + 4 : bins);
    for (auto& m : out) m.create(rows, cols, CV_32F);
    std::vector<float*> out_row(out.size());
    for (int y = 0; y < rows; ++y) {
        for (size_t i = 0; i < out.size(); ++i) out_row[i] = out[i].ptr<float>(y);
        const float* above = &inverse_norm[static_cast<size_t>(y) * bcols];
        const float* below = above + bcols;
        for (int x = 0; x < cols; ++x) {
            // The four 2x2 blocks containing the cell: up-left, up-right, down-left, down-right.
            const float n[4] = {above[x], above[x + 1], below[x], below[x + 1]};
            const float* hc = cell_at(y, x);
            float texture[4] = {0, 0, 0, 0};
            for (int o = 0; o < bins; ++o) {
                float s = 0.0f;
                for (int j = 0; j < 4; ++j) {
                    const float v = std::min(hc[o] * n[j], options.truncation);
                    s += v;
                    texture[j] += v;
                }
                out_row[o][x] = 0.5f * s;
            }
            if (!full) continue;
            for (int o = 0; o < half; ++o) {
                float s = 0.0f;
                for (float nk : n) s += std::min((hc[o] + hc[o + half]) * nk, options.truncation);
                out_row[bins + o][x] = 0.5f * s;
            }
            for (int j = 0; j < 4; ++j) out_row[bins + half + j][x] = 0.2357f * texture[j];
        }
    }
    return out;
}

}  // namespace rgbdbench::otr
