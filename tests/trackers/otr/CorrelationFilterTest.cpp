// The CSR-DCF core: learning, localisation and the mask constraint.
#include "core/CorrelationFilter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "SyntheticImages.h"

namespace rgbdbench::otr {
namespace {

using testing::RandomMap;

// m circularly shifted by (dx, dy) with sub-pixel precision (Fourier phase ramp).
cv::Mat CircularShift(const cv::Mat& m, double dx, double dy) {
    cv::Mat spectrum = Fft(m);
    for (int y = 0; y < m.rows; ++y) {
        const int ky = y <= m.rows / 2 ? y : y - m.rows;
        for (int x = 0; x < m.cols; ++x) {
            const int kx = x <= m.cols / 2 ? x : x - m.cols;
            // Nyquist bins of even sizes: keep them real so that the result stays real.
            const bool nyquist =
                (m.cols % 2 == 0 && x == m.cols / 2) || (m.rows % 2 == 0 && y == m.rows / 2);
            auto& v = spectrum.at<cv::Vec2f>(y, x);
            if (nyquist) {
                v = {0, 0};
                continue;
            }
            const double phase = -2 * CV_PI * (kx * dx / m.cols + ky * dy / m.rows);
            const std::complex<double> c =
                std::complex<double>(v[0], v[1]) * std::polar(1.0, phase);
            v = {static_cast<float>(c.real()), static_cast<float>(c.imag())};
        }
    }
    return InverseFftReal(spectrum);
}

std::vector<cv::Mat> Channels(cv::Size size, int count, int seed) {
    std::vector<cv::Mat> c;
    for (int i = 0; i < count; ++i) c.push_back(RandomMap(size, seed + i));
    return c;
}

struct Learnt {
    std::vector<cv::Mat> filter;
    std::vector<float> weights;
};

Learnt LearnOn(const std::vector<cv::Mat>& channels, const cv::Mat& mask) {
    const cv::Size size = channels[0].size();
    const cv::Mat label = Fft(GaussianLabel(size, 1.0));
    const auto spectra = Fft(channels);
    Learnt l;
    l.filter = LearnConstrainedFilter(spectra, label, mask);
    l.weights = ChannelReliability(spectra, l.filter);
    return l;
}

cv::Mat BoxMask(cv::Size size, cv::Rect box) {
    cv::Mat m = cv::Mat::zeros(size, CV_32F);
    m(box).setTo(1.0f);
    return m;
}

TEST(CorrelationFilter, CircularlyShiftedTrainingPatchIsLocalisedAtTheShift) {
    const cv::Size size(48, 40);
    // Reference patches are zero-band-limited at Nyquist so that the shift is exact.
    std::vector<cv::Mat> train = Channels(size, 4, 1);
    for (auto& c : train) c = CircularShift(c, 0, 0);
    const Learnt l = LearnOn(train, BoxMask(size, cv::Rect(8, 6, 32, 28)));
    const std::vector<std::pair<double, double>> shifts = {{0, 0},   {5, -3},       {-7, 4},
                                                           {2.5, 0}, {-1.25, 3.75}, {10.4, -6.6}};
    for (const auto& [dx, dy] : shifts) {
        std::vector<cv::Mat> test;
        for (const auto& c : train) test.push_back(CircularShift(c, dx, dy));
        const Peak p = FindPeak(WeightedResponse(Fft(test), l.filter, l.weights));
        EXPECT_NEAR(p.displacement.x, dx, 0.1) << "shift " << dx << ", " << dy;
        EXPECT_NEAR(p.displacement.y, dy, 0.1) << "shift " << dx << ", " << dy;
        EXPECT_GT(p.value, 0.2f);
    }
}

TEST(CorrelationFilter, LearntFilterIsZeroOutsideTheMask) {
    const cv::Size size(40, 40);
    const cv::Mat mask = BoxMask(size, cv::Rect(12, 10, 14, 20));
    const Learnt l = LearnOn(Channels(size, 3, 7), mask);
    for (const auto& h : l.filter) {
        const cv::Mat spatial = InverseFftReal(h);
        double inside = 0, outside = 0;
        cv::minMaxLoc(cv::abs(spatial.mul(mask)), nullptr, &inside);
        cv::minMaxLoc(cv::abs(spatial.mul(1.0f - mask)), nullptr, &outside);
        EXPECT_GT(inside, 1e-4);
        EXPECT_LE(outside, 1e-6 * inside);
    }
}

TEST(CorrelationFilter, ChannelReliabilityIsANormalisedNonNegativeWeighting) {
    const cv::Size size(32, 32);
    const Learnt l = LearnOn(Channels(size, 5, 3), cv::Mat::ones(size, CV_32F));
    float sum = 0;
    for (float w : l.weights) {
        EXPECT_GE(w, 0.0f);
        sum += w;
    }
    EXPECT_NEAR(sum, 1.0f, 1e-5f);
}

TEST(CorrelationFilter, PeakWrapsAroundAndIsSubPixel) {
    const cv::Size size(20, 16);
    cv::Mat r = cv::Mat::zeros(size, CV_32F);
    // A peak at (-2, -1), i.e. index (18, 15), slightly towards -x.
    r.at<float>(15, 18) = 1.0f;
    r.at<float>(15, 17) = 0.5f;
    r.at<float>(15, 19) = 0.3f;
    const Peak p = FindPeak(r);
    EXPECT_LT(p.displacement.x, -2.0f);
    EXPECT_GT(p.displacement.x, -2.5f);
    EXPECT_NEAR(p.displacement.y, -1.0f, 1e-6);
    EXPECT_FLOAT_EQ(p.value, 1.0f);
}

TEST(CorrelationFilter, GaussianLabelPeaksAtTheOriginAndIsSymmetricUnderWrap) {
    const cv::Mat g = GaussianLabel(cv::Size(10, 10), 1.0);
    EXPECT_FLOAT_EQ(g.at<float>(0, 0), 1.0f);
    EXPECT_FLOAT_EQ(g.at<float>(0, 1), g.at<float>(0, 9));
    EXPECT_FLOAT_EQ(g.at<float>(2, 0), g.at<float>(8, 0));
}

// Two Gaussian bumps of heights 1 and `second` on a zero background.
cv::Mat TwoPeaks(float second) {
    cv::Mat r = cv::Mat::zeros(40, 40, CV_32F);
    for (int y = 0; y < 40; ++y)
        for (int x = 0; x < 40; ++x) {
            const float a = std::exp(-((x - 10) * (x - 10) + (y - 12) * (y - 12)) / 8.0f);
            const float b = std::exp(-((x - 28) * (x - 28) + (y - 25) * (y - 25)) / 8.0f);
            r.at<float>(y, x) = std::max(a, second * b);
        }
    return r;
}

TEST(CorrelationFilter, SecondPeakRatioMeasuresTheRunnerUp) {
    EXPECT_NEAR(SecondPeakRatio(TwoPeaks(0.3f)), 0.3f, 1e-4f);
    EXPECT_NEAR(SecondPeakRatio(TwoPeaks(0.8f)), 0.8f, 1e-4f);
    EXPECT_NEAR(SecondPeakRatio(TwoPeaks(0.0f)), 0.0f,
                1e-4f);  // one peak: its shoulders don't count
    EXPECT_FLOAT_EQ(SecondPeakRatio(cv::Mat(8, 8, CV_32F, cv::Scalar(0.2f))), 0.0f);  // flat
}

TEST(CorrelationFilter, DetectionReliabilityIsOneMinusTheRatioAtLeastAHalf) {
    // A filter that is a delta: each channel's response is its feature map itself.
    const cv::Mat delta = [] {
        cv::Mat d = cv::Mat::zeros(40, 40, CV_32F);
        d.at<float>(0, 0) = 1.0f;
        return Fft(d);
    }();
    const std::vector<cv::Mat> features = {Fft(TwoPeaks(0.3f)), Fft(TwoPeaks(0.8f)),
                                           Fft(TwoPeaks(0.0f))};
    const std::vector<float> r = DetectionReliability(features, {delta, delta, delta});
    ASSERT_EQ(r.size(), 3u);
    EXPECT_NEAR(r[0], 0.7f, 1e-3f);
    EXPECT_FLOAT_EQ(r[1], 0.5f);  // 1 - 0.8 = 0.2, clamped
    EXPECT_NEAR(r[2], 1.0f, 1e-3f);
}

}  // namespace
}  // namespace rgbdbench::otr
