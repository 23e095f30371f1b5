// The discrete Fourier transforms of the correlation filters (learning, localisation,
// re-detection), computed with FFTW 3 in single precision (libfftw3-dev).
//
// Conventions (those of cv::dft, so that either can be used): spectra are CV_32FC2 full complex
// DFTs of real CV_32F maps, the forward transform unscaled, the inverse scaled by 1 / (rows *
// cols). FFTW computes only half of a real map's spectrum (columns 0 .. cols / 2); Fft fills the
// other half by conjugate symmetry, so the full spectrum is exactly conjugate-symmetric, and
// InverseFftReal reads only columns 0 .. cols / 2 (as OpenCV's complex-to-real inverse does).
//
// Plans are made with FFTW_ESTIMATE, which chooses the algorithm from the size alone: the same
// size always gives the same plan and so the same rounding, and a run's boxes do not depend on
// timing (FFTW_MEASURE times candidate plans and can choose differently from run to run). Each
// thread keeps its own plans and buffers (the few most recently used sizes); making a plan is
// serialised, executing one is not. Measured against cv::dft in bench/ (Fft/*).
#pragma once

#include <opencv2/core.hpp>
#include <vector>

namespace rgbdbench::otr {

// Forward DFT of a real CV_32F map (any size >= 1 x 1, any step): CV_32FC2 of the same size.
cv::Mat Fft(const cv::Mat& real);
std::vector<cv::Mat> Fft(const std::vector<cv::Mat>& real);
// Real part of the scaled inverse DFT of a conjugate-symmetric CV_32FC2 spectrum: CV_32F.
cv::Mat InverseFftReal(const cv::Mat& spectrum);

}  // namespace rgbdbench::otr
