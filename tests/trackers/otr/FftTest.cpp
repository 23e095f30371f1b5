// The filters' Fourier transforms (FFTW): the DFT's definition and properties, written from the
// definition X(u, v) = sum_y sum_x f(y, x) exp(-2 pi i (u y / rows + v x / cols)), and
// agreement with OpenCV's cv::dft, whose conventions they keep.
#include "core/Fft.h"

#include <gtest/gtest.h>

#include <complex>
#include <stdexcept>
#include <thread>
#include <vector>

#include "SyntheticImages.h"

namespace rgbdbench::otr {
namespace {

using testing::RandomMap;

// The DFT by its definition, in double precision.
std::complex<double> DftAt(const cv::Mat& f, int u, int v) {
    std::complex<double> sum = 0;
    for (int y = 0; y < f.rows; ++y)
        for (int x = 0; x < f.cols; ++x)
            sum += static_cast<double>(f.at<float>(y, x)) *
                   std::polar(1.0, -2 * CV_PI *
                                       (static_cast<double>(u) * y / f.rows +
                                        static_cast<double>(v) * x / f.cols));
    return sum;
}

double MaxAbs(const cv::Mat& m) { return cv::norm(m, cv::NORM_INF); }

// Sizes: powers of two, odd, prime (the template's 37, 43, 47 cells), a row and a column.
const std::vector<cv::Size> kSizes = {{1, 1},  {8, 8},  {50, 50}, {37, 37}, {47, 43},
                                      {9, 16}, {1, 20}, {13, 1},  {64, 45}, {200, 150}};

TEST(Fft, MatchesTheDefinitionAtEveryFrequency) {
    for (const cv::Size size :
         {cv::Size(1, 1), cv::Size(7, 5), cv::Size(8, 6), cv::Size(1, 9), cv::Size(10, 1)}) {
        const cv::Mat f = RandomMap(size, 3);
        const cv::Mat spectrum = Fft(f);
        ASSERT_EQ(spectrum.type(), CV_32FC2);
        ASSERT_EQ(spectrum.size(), size);
        for (int u = 0; u < size.height; ++u)
            for (int v = 0; v < size.width; ++v) {
                const std::complex<double> want = DftAt(f, u, v);
                const cv::Vec2f got = spectrum.at<cv::Vec2f>(u, v);
                EXPECT_NEAR(got[0], want.real(), 1e-4 * (1 + std::abs(want)))
                    << size << " at " << u << "," << v;
                EXPECT_NEAR(got[1], want.imag(), 1e-4 * (1 + std::abs(want)))
                    << size << " at " << u << "," << v;
            }
    }
}

TEST(Fft, AgreesWithOpenCvAndTheInverseRecoversTheMap) {
    for (const cv::Size size : kSizes) {
        const cv::Mat f = RandomMap(size, 5);
        cv::Mat reference;
        cv::dft(f, reference, cv::DFT_COMPLEX_OUTPUT);
        const cv::Mat spectrum = Fft(f);
        const double scale = 1 + MaxAbs(reference);
        EXPECT_LT(MaxAbs(spectrum - reference) / scale, 1e-5) << size;
        const cv::Mat back = InverseFftReal(spectrum);
        ASSERT_EQ(back.type(), CV_32F);
        ASSERT_EQ(back.size(), size);
        EXPECT_LT(MaxAbs(back - f), 1e-4) << size;
        cv::Mat reference_back;
        cv::idft(reference, reference_back, cv::DFT_SCALE | cv::DFT_REAL_OUTPUT);
        EXPECT_LT(MaxAbs(InverseFftReal(reference) - reference_back), 1e-4) << size;
    }
}

TEST(Fft, TheSpectrumOfARealMapIsConjugateSymmetric) {
    for (const cv::Size size : kSizes) {
        const cv::Mat spectrum = Fft(RandomMap(size, 7));
        for (int u = 0; u < size.height; ++u)
            for (int v = 0; v < size.width; ++v) {
                const cv::Vec2f a = spectrum.at<cv::Vec2f>(u, v);
                const cv::Vec2f b = spectrum.at<cv::Vec2f>((size.height - u) % size.height,
                                                           (size.width - v) % size.width);
                // Columns 0 and cols / 2 are their own mirror: FFTW computes both of a pair
                // there, equal up to rounding; every other pair is an exact copy.
                if (v == 0 || 2 * v == size.width) {
                    EXPECT_NEAR(a[0], b[0], 1e-4 * (1 + std::abs(a[0]))) << size;
                    EXPECT_NEAR(a[1], -b[1], 1e-4 * (1 + std::abs(a[1]))) << size;
                } else {
                    EXPECT_EQ(a, cv::Vec2f(b[0], -b[1])) << size << " at " << u << "," << v;
                }
            }
    }
}

TEST(Fft, AShiftIsAPhaseRamp) {
    // f shifted circularly by (dx, dy) has spectrum F(u, v) exp(-2 pi i (u dy / rows + v dx /
    // cols)).
    const cv::Mat f = RandomMap(cv::Size(30, 20), 9);
    const int dx = 4, dy = 3;
    cv::Mat g(f.size(), CV_32F);
    for (int y = 0; y < f.rows; ++y)
        for (int x = 0; x < f.cols; ++x)
            g.at<float>((y + dy) % f.rows, (x + dx) % f.cols) = f.at<float>(y, x);
    const cv::Mat F = Fft(f), G = Fft(g);
    for (int u = 0; u < f.rows; ++u)
        for (int v = 0; v < f.cols; ++v) {
            const cv::Vec2f a = F.at<cv::Vec2f>(u, v), b = G.at<cv::Vec2f>(u, v);
            const std::complex<double> want =
                std::complex<double>(a[0], a[1]) *
                std::polar(1.0, -2 * CV_PI *
                                    (static_cast<double>(u) * dy / f.rows +
                                     static_cast<double>(v) * dx / f.cols));
            EXPECT_NEAR(b[0], want.real(), 1e-3);
            EXPECT_NEAR(b[1], want.imag(), 1e-3);
        }
}

TEST(Fft, ReadsRegionsOfLargerMatsAndLeavesItsInputAlone) {
    const cv::Mat big = RandomMap(cv::Size(64, 48), 11);
    const cv::Mat roi = big(cv::Rect(5, 7, 33, 21));  // not continuous
    ASSERT_FALSE(roi.isContinuous());
    const cv::Mat copy = roi.clone();
    EXPECT_EQ(MaxAbs(Fft(roi) - Fft(copy)), 0.0);
    EXPECT_EQ(MaxAbs(roi - copy), 0.0);
    const cv::Mat spectrum = Fft(copy);
    const cv::Mat spectrum_copy = spectrum.clone();
    const cv::Mat padded = cv::Mat::zeros(40, 50, CV_32FC2);
    spectrum.copyTo(padded(cv::Rect(3, 4, 33, 21)));
    EXPECT_EQ(MaxAbs(InverseFftReal(padded(cv::Rect(3, 4, 33, 21))) - InverseFftReal(spectrum)),
              0.0);
    EXPECT_EQ(MaxAbs(spectrum - spectrum_copy), 0.0);  // the inverse works on a copy
}

TEST(Fft, TheSameInputGivesTheSameBitsInEveryThread) {
    // Each thread plans for itself; plans of one size are the same (FFTW_ESTIMATE), so the
    // results are identical, also with more sizes than a thread keeps plans for.
    std::vector<cv::Mat> maps;
    for (int n = 20; n < 40; ++n) maps.push_back(RandomMap(cv::Size(n, n + 1), n));
    std::vector<cv::Mat> reference;
    for (const auto& m : maps) reference.push_back(Fft(m));
    std::vector<std::vector<cv::Mat>> results(2);
    std::vector<std::thread> threads;
    for (size_t t = 0; t < results.size(); ++t)
        threads.emplace_back([&, t] {
            for (int round = 0; round < 3; ++round)
                for (const auto& m : maps) results[t].push_back(InverseFftReal(Fft(m)));
        });
    for (auto& t : threads) t.join();
    for (const auto& r : results) {
        ASSERT_EQ(r.size(), 3 * maps.size());
        for (size_t i = 0; i < r.size(); ++i)
            EXPECT_EQ(MaxAbs(r[i] - InverseFftReal(reference[i % maps.size()])), 0.0) << i;
    }
}

TEST(Fft, RejectsWhatIsNotARealMapOrASpectrum) {
    EXPECT_THROW(Fft(cv::Mat()), std::invalid_argument);
    EXPECT_THROW(Fft(cv::Mat::zeros(4, 4, CV_64F)), std::invalid_argument);
    EXPECT_THROW(Fft(cv::Mat::zeros(4, 4, CV_32FC2)), std::invalid_argument);
    EXPECT_THROW(InverseFftReal(cv::Mat()), std::invalid_argument);
    EXPECT_THROW(InverseFftReal(cv::Mat::zeros(4, 4, CV_32F)), std::invalid_argument);
}

}  // namespace
}  // namespace rgbdbench::otr
