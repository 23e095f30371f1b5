#include "Fhog.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rgbdbench::otr {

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

    // Orientation histograms, bilinear in space and linear in orientation.
    std::vector<float> hist(static_cast<size_t>(rows) * cols * bins, 0.0f);
    auto add = [&](int cy, int cx, int b, float v) {
        if (cy < 0 || cx < 0 || cy >= rows || cx >= cols) return;
        hist[(static_cast<size_t>(cy) * cols + cx) * bins + b] += v;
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
            float angle = std::atan2(gy, gx);
            if (angle < 0) angle += static_cast<float>(2.0 * CV_PI);
            const float fb = angle * kBinPerRad;
            const int b0 = static_cast<int>(fb) % bins;
            const int b1 = (b0 + 1) % bins;
            const float wb = fb - std::floor(fb);
            const float fx = (x + 0.5f) / cell - 0.5f;
            const int ix = static_cast<int>(std::floor(fx));
            const float wx = fx - ix;
            const float w00 = (1 - wy) * (1 - wx), w01 = (1 - wy) * wx, w10 = wy * (1 - wx),
                        w11 = wy * wx;
            for (int k = 0; k < 2; ++k) {
                const int b = k == 0 ? b0 : b1;
                const float v = mag * (k == 0 ? 1 - wb : wb);
                add(iy, ix, b, v * w00);
                add(iy, ix + 1, b, v * w01);
                add(iy + 1, ix, b, v * w10);
                add(iy + 1, ix + 1, b, v * w11);
            }
        }
    }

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

    std::vector<cv::Mat> out(bins);
    for (auto& m : out) m.create(rows, cols, CV_32F);
    const float kEps = 1e-4f;
    for (int y = 0; y < rows; ++y) {
        for (int x = 0; x < cols; ++x) {
            // The four 2x2 blocks containing the cell.
            float n[4];
            int k = 0;
            for (int dy = -1; dy <= 0; ++dy)
                for (int dx = -1; dx <= 0; ++dx)
                    n[k++] = 1.0f / std::sqrt(E(y + dy, x + dx) + E(y + dy + 1, x + dx) +
                                              E(y + dy, x + dx + 1) + E(y + dy + 1, x + dx + 1) +
                                              kEps);
            const float* hc = &hist[(static_cast<size_t>(y) * cols + x) * bins];
            for (int o = 0; o < bins; ++o) {
                float s = 0.0f;
                for (float nk : n) s += std::min(hc[o] * nk, options.truncation);
                out[o].at<float>(y, x) = 0.5f * s;
            }
        }
    }
    return out;
}

}  // namespace rgbdbench::otr
