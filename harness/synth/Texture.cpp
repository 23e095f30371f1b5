#include "harness/synth/Texture.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace rgbdbench::synth {

namespace {

int Uniform(Rng& rng, int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); }

cv::Scalar Shade(const cv::Vec3b& c, double factor) {
    return cv::Scalar(std::clamp(c[0] * factor, 0.0, 255.0), std::clamp(c[1] * factor, 0.0, 255.0),
                      std::clamp(c[2] * factor, 0.0, 255.0));
}

cv::Scalar RandomColor(Rng& rng) {
    return cv::Scalar(Uniform(rng, 20, 235), Uniform(rng, 20, 235), Uniform(rng, 20, 235));
}

// Lines of word-like dark blocks inside rect.
void DrawTextLines(cv::Mat& image, const cv::Rect& rect, int line_px, const cv::Scalar& ink,
                   Rng& rng) {
    for (int y = rect.y; y + line_px <= rect.y + rect.height; y += line_px * 2) {
        int x = rect.x;
        while (x < rect.x + rect.width - line_px) {
            const int word = std::min(Uniform(rng, line_px, line_px * 5), rect.x + rect.width - x);
            cv::rectangle(image, cv::Rect(x, y, word, line_px), ink, cv::FILLED);
            x += word + Uniform(rng, line_px / 2 + 1, line_px);
        }
    }
}

}  // namespace

cv::Mat MakeCheckerTexture(int size_px, int cells, const cv::Vec3b& a, const cv::Vec3b& b) {
    cv::Mat t(size_px, size_px, CV_8UC3);
    const int cell = std::max(1, size_px / cells);
    for (int y = 0; y < size_px; ++y)
        for (int x = 0; x < size_px; ++x)
            t.at<cv::Vec3b>(y, x) = ((x / cell + y / cell) % 2) ? a : b;
    return t;
}

cv::Mat MakeStripeTexture(int size_px, int period_px, double angle_deg, const cv::Vec3b& a,
                          const cv::Vec3b& b) {
    cv::Mat t(size_px, size_px, CV_8UC3);
    const double c = std::cos(angle_deg * CV_PI / 180), s = std::sin(angle_deg * CV_PI / 180);
    for (int y = 0; y < size_px; ++y)
        for (int x = 0; x < size_px; ++x) {
            const double u = x * c + y * s;
            const int k = static_cast<int>(std::floor(u / (period_px / 2.0)));
            t.at<cv::Vec3b>(y, x) = (k % 2 == 0) ? a : b;
        }
    return t;
}

cv::Mat MakeNoiseTexture(int size_px, int feature_px, const cv::Vec3b& base, double amplitude,
                         Rng& rng) {
    const int grid = std::max(2, size_px / std::max(1, feature_px));
    cv::Mat small(grid, grid, CV_32F);
    std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
    for (int y = 0; y < grid; ++y)
        for (int x = 0; x < grid; ++x) small.at<float>(y, x) = unit(rng);
    cv::Mat big;
    cv::resize(small, big, cv::Size(size_px, size_px), 0, 0, cv::INTER_CUBIC);
    cv::Mat fine(size_px, size_px, CV_32F);
    for (int y = 0; y < size_px; ++y)
        for (int x = 0; x < size_px; ++x) fine.at<float>(y, x) = 0.25f * unit(rng);
    cv::Mat t(size_px, size_px, CV_8UC3);
    for (int y = 0; y < size_px; ++y)
        for (int x = 0; x < size_px; ++x) {
            const double v = amplitude * (big.at<float>(y, x) + fine.at<float>(y, x));
            for (int c = 0; c < 3; ++c)
                t.at<cv::Vec3b>(y, x)[c] = cv::saturate_cast<uchar>(base[c] + v);
        }
    return t;
}

cv::Mat MakeWoodTexture(int size_px, int planks, const cv::Vec3b& base, Rng& rng) {
    cv::Mat t = MakeNoiseTexture(size_px, size_px / 24, base, 10, rng);
    const int plank = std::max(1, size_px / planks);
    std::uniform_real_distribution<double> tone(0.8, 1.15), phase(0, 6.28);
    for (int p = 0; p < planks; ++p) {
        const double f = tone(rng), ph = phase(rng);
        for (int y = p * plank; y < std::min(size_px, (p + 1) * plank); ++y)
            for (int x = 0; x < size_px; ++x) {
                const double grain =
                    1.0 + 0.06 * std::sin(x * 0.02 + ph + 2.5 * std::sin(y * 0.15 + ph));
                cv::Vec3b& px = t.at<cv::Vec3b>(y, x);
                for (int c = 0; c < 3; ++c) px[c] = cv::saturate_cast<uchar>(px[c] * f * grain);
            }
        cv::line(t, {0, p * plank}, {size_px - 1, p * plank}, Shade(base, 0.45), 2);
    }
    return t;
}

cv::Mat MakeBookCoverTexture(int width_px, int height_px, const cv::Vec3b& background, Rng& rng) {
    cv::Mat t = MakeNoiseTexture(std::max(width_px, height_px), 24, background, 6,
                                 rng)(cv::Rect(0, 0, width_px, height_px))
                    .clone();
    const int m = width_px / 12;
    cv::rectangle(t, cv::Rect(m / 2, m / 2, width_px - m, height_px - m), Shade(background, 0.6),
                  2);
    // Title block and author line.
    const cv::Scalar title_ink = Shade(background, 0.25);
    cv::rectangle(t, cv::Rect(m, m, width_px - 2 * m, height_px / 7), Shade(background, 1.35),
                  cv::FILLED);
    DrawTextLines(t, cv::Rect(m + 6, m + 8, width_px - 2 * m - 12, height_px / 7 - 12),
                  std::max(4, height_px / 40), title_ink, rng);
    // Picture: a panel with a few random shapes.
    const cv::Rect picture(m, m + height_px / 7 + m / 2, width_px - 2 * m, height_px * 2 / 5);
    cv::rectangle(t, picture, RandomColor(rng), cv::FILLED);
    for (int i = 0; i < 6; ++i) {
        const cv::Point c(picture.x + Uniform(rng, 0, picture.width),
                          picture.y + Uniform(rng, 0, picture.height));
        const int r = Uniform(rng, picture.width / 12, picture.width / 4);
        if (i % 2 == 0) cv::circle(t, c, r, RandomColor(rng), cv::FILLED, cv::LINE_AA);
        else
            cv::rectangle(t, cv::Rect(c.x - r, c.y - r / 2, 2 * r, r), RandomColor(rng),
                          cv::FILLED);
    }
    cv::Mat panel = t(picture);
    cv::rectangle(panel, cv::Rect(0, 0, picture.width, picture.height), Shade(background, 0.3), 3);
    // Blurb text below.
    const int text_y = picture.y + picture.height + m / 2;
    DrawTextLines(t, cv::Rect(m, text_y, width_px - 2 * m, height_px - text_y - m),
                  std::max(3, height_px / 70), Shade(background, 0.35), rng);
    return t;
}

cv::Mat MakePageEdgeTexture(int width_px, int height_px, Rng& rng) {
    cv::Mat t(height_px, width_px, CV_8UC3, cv::Scalar(236, 232, 218));
    for (int y = 0; y < height_px; y += 2) {
        const int v = Uniform(rng, 196, 226);
        cv::line(t, {0, y}, {width_px - 1, y}, cv::Scalar(v, v, v - 10));
    }
    return t;
}

cv::Mat MakeSpineTexture(int width_px, int height_px, const cv::Vec3b& background, Rng& rng) {
    cv::Mat t = MakeNoiseTexture(std::max(width_px, height_px), 16, background, 6,
                                 rng)(cv::Rect(0, 0, width_px, height_px))
                    .clone();
    const int strip = std::max(4, width_px / 3);
    cv::rectangle(t, cv::Rect((width_px - strip) / 2, height_px / 8, strip, height_px / 2),
                  Shade(background, 1.5), cv::FILLED);
    for (int y = height_px / 8 + 6; y < height_px * 5 / 8 - 6; y += Uniform(rng, 10, 22))
        cv::rectangle(t, cv::Rect((width_px - strip) / 2 + 3, y, strip - 6, 6),
                      Shade(background, 0.3), cv::FILLED);
    cv::rectangle(t, cv::Rect(0, height_px * 7 / 8, width_px, height_px / 16),
                  Shade(background, 0.5), cv::FILLED);
    return t;
}

cv::Mat MakeCartonTexture(int width_px, int height_px, const cv::Vec3b& background, Rng& rng) {
    cv::Mat t(height_px, width_px, CV_8UC3,
              cv::Scalar(background[0], background[1], background[2]));
    const int bands = Uniform(rng, 2, 4);
    for (int b = 0; b < bands; ++b) {
        const int y = Uniform(rng, 0, height_px - height_px / 8);
        cv::rectangle(t, cv::Rect(0, y, width_px, Uniform(rng, height_px / 20, height_px / 8)),
                      RandomColor(rng), cv::FILLED);
    }
    cv::circle(t, {width_px / 2, height_px * 2 / 5}, std::min(width_px, height_px) / 4,
               RandomColor(rng), cv::FILLED, cv::LINE_AA);
    cv::circle(t, {width_px / 2, height_px * 2 / 5}, std::min(width_px, height_px) / 4,
               cv::Scalar(250, 250, 250), 4, cv::LINE_AA);
    DrawTextLines(
        t, cv::Rect(width_px / 8, height_px / 2 + height_px / 8, width_px * 3 / 4, height_px / 4),
        std::max(4, height_px / 45), Shade(background, 0.3), rng);
    DrawTextLines(t, cv::Rect(width_px / 6, height_px / 14, width_px * 2 / 3, height_px / 10),
                  std::max(6, height_px / 22), cv::Scalar(250, 250, 250), rng);
    return t;
}

}  // namespace rgbdbench::synth
