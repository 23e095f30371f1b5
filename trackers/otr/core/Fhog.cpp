#include "Fhog.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rgbdbench::otr {

namespace {

// atan2(y, x) in [0, 2 pi) to within 2e-5 rad (a degree-9 odd polynomial for atan on [0, 1],
// Abramowitz & Stegun 4.4.49), several times cheaper than std::atan2; one orientation bin is
// 2 pi / 18 = 0.35 rad wide.
inline float FastAngle(float y, float x) {
    const float ax = std::abs(x), ay = std::abs(y);
    const float lo = std::min(ax, ay), hi = std::max(ax, ay);
    const float z = hi > 0 ? lo / hi : 0.0f, z2 = z * z;
    float a = z * (0.9998660f +
                   z2 * (-0.3302995f + z2 * (0.1801410f + z2 * (-0.0851330f + z2 * 0.0208351f))));
    if (ay > ax) a = 1.57079633f - a;
    if (x < 0) a = 3.14159265f - a;
    if (y < 0) a = 6.28318531f - a;
    return a >= 6.28318531f ? 0.0f : a;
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
    for (int y = 0; y < h; ++y) {
        const uchar* up = image.ptr<uchar>(std::max(y - 1, 0));
        const uchar* dn = image.ptr<uchar>(std::min(y + 1, image.rows - 1));
        const uchar* row = image.ptr<uchar>(y);
        const float fy = (y + 0.5f) / cell - 0.5f;
        const int iy = static_cast<int>(std::floor(fy));
        const float wy = fy - iy;
        for (int x = 0; x < w; ++x) {
            const int xl = std::max(x - 1, 0), xr = std::min(x + 1, image.cols - 1);
            float best = -1.0f, gx = 0.0f, gy = 0.0f;
            for (int c = 0; c < ch; ++c) {
                const float dx = static_cast<float>(row[xr * ch + c]) - row[xl * ch + c];
                const float dy = static_cast<float>(dn[x * ch + c]) - up[x * ch + c];
                const float m = dx * dx + dy * dy;
                if (m > best) best = m, gx = dx, gy = dy;
            }
            const float mag = std::sqrt(best);
            if (mag == 0.0f) continue;
            const float fb = FastAngle(gy, gx) * kBinPerRad;
            const int b0 = static_cast<int>(fb) % bins;
            const int b1 = (b0 + 1) % bins;
            const float wb = fb - std::floor(fb);
            const float fx = (x + 0.5f) / cell - 0.5f;
            const int ix = static_cast<int>(std::floor(fx));
            const float wx = fx - ix;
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

    std::vector<float> hist(static_cast<size_t>(rows) * cols * bins);
    for (int y = 0; y < rows; ++y)
        std::copy_n(cell_at(y, 0), static_cast<size_t>(cols) * bins,
                    &hist[static_cast<size_t>(y) * cols * bins]);

    // Energy of each cell's contrast-insensitive histogram.
    std::vector<float> energy(static_cast<size_t>(rows) * cols, 0.0f);
    for (int i = 0; i < rows * cols; ++i) {
        const float* hc = &hist[static_cast<size_t>(i) * bins];
        float e = 0.0f;
        for (int o = 0; o < half; ++o) e += (hc[o] + hc[o + half]) * (hc[o] + hc[o + half]);
        energy[i] = e;
    }
    auto E = [&](int y, int x) {
        y = std::clamp(y, 0, rows - 1);
        x = std::clamp(x, 0, cols - 1);
        return energy[static_cast<size_t>(y) * cols + x];
    };

    const bool full = options.insensitive_and_texture;
    std::vector<cv::Mat> out(full ? bins + half + 4 : bins);
    for (auto& m : out) m.create(rows, cols, CV_32F);
    const float kEps = 1e-4f;
    for (int y = 0; y < rows; ++y) {
        for (int x = 0; x < cols; ++x) {
            // The four 2x2 blocks containing the cell.
            float n[4];
            int k = 0;
            for (int dy = -1; dy <= 0; ++dy)
                for (int dx = -1; dx <= 0; ++dx)
                    n[k++] =
                        1.0f / std::sqrt(E(y + dy, x + dx) + E(y + dy + 1, x + dx) +
                                         E(y + dy, x + dx + 1) + E(y + dy + 1, x + dx + 1) + kEps);
            const float* hc = &hist[(static_cast<size_t>(y) * cols + x) * bins];
            float texture[4] = {0, 0, 0, 0};
            for (int o = 0; o < bins; ++o) {
                float s = 0.0f;
                for (int j = 0; j < 4; ++j) {
                    const float v = std::min(hc[o] * n[j], options.truncation);
                    s += v;
                    texture[j] += v;
                }
                out[o].at<float>(y, x) = 0.5f * s;
            }
            if (!full) continue;
            for (int o = 0; o < half; ++o) {
                float s = 0.0f;
                for (float nk : n) s += std::min((hc[o] + hc[o + half]) * nk, options.truncation);
                out[bins + o].at<float>(y, x) = 0.5f * s;
            }
            for (int j = 0; j < 4; ++j) out[bins + half + j].at<float>(y, x) = 0.2357f * texture[j];
        }
    }
    return out;
}

}  // namespace rgbdbench::otr
