// The CSR-DCF core (Lukezic et al., IJCV 2018): a multi-channel correlation filter learnt in
// the Fourier domain by ADMM under a spatial-reliability mask, channel reliability weights, and
// localisation by the channel-weighted response with a sub-pixel peak.
//
// Conventions: spectra are CV_32FC2 full complex DFTs (Fft.h: unscaled forward, scaled
// inverse); the desired output g has its peak at (0, 0) (wrap-around), so the response peak
// index is the displacement of the target from the patch centre, in cells.
#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "Fft.h"

namespace rgbdbench::otr {

struct AdmmOptions {
    float lambda = 0.05f;  // filter regulariser (mu0 / 100 in the reference)
    float mu0 = 5.0f;      // initial ADMM penalty
    float beta = 3.0f;     // penalty growth per iteration
    float mu_max = 20.0f;  // penalty cap
    int iterations = 4;
};

// Gaussian desired output of size, sigma in cells, peak 1 at (0, 0) with wrap-around.
cv::Mat GaussianLabel(cv::Size size, double sigma);
// Separable Hann window of size (CV_32F, 0 at the border, 1 in the centre).
cv::Mat HannWindow(cv::Size size);

// Learns the filter spectra H_d (one per feature channel) from the feature spectra F_d, the
// label spectrum Y and the binary mask P (CV_32F, 0 or 1, the size of the maps):
//   min sum_d |F_d . conj(H_d) - Y|^2 + lambda |h_d|^2  s.t.  h_d = P . h_d
// Invariant of the result: real(IFFT(H_d)) is exactly zero where P is zero.
std::vector<cv::Mat> LearnConstrainedFilter(const std::vector<cv::Mat>& features_fft,
                                            const cv::Mat& label_fft, const cv::Mat& mask,
                                            const AdmmOptions& options = {});

// Per-channel response IFFT(F_d . conj(H_d)), real.
cv::Mat ChannelResponse(const cv::Mat& feature_fft, const cv::Mat& filter_fft);
// sum_d weights_d * IFFT(F_d . conj(H_d)), computed with one inverse DFT.
cv::Mat WeightedResponse(const std::vector<cv::Mat>& features_fft,
                         const std::vector<cv::Mat>& filter_fft, const std::vector<float>& weights);

// Channel learning reliability: the maximum of each channel's response on its training
// features, normalised to sum 1 (uniform if all are <= 0).
std::vector<float> ChannelReliability(const std::vector<cv::Mat>& features_fft,
                                      const std::vector<cv::Mat>& filter_fft);

// Channel detection reliability (CSR-DCF's, used by the OTR reference code too): for each
// channel's response to the search features, 1 - (second-highest local maximum / highest),
// at least 0.5; 1 when the response is flat. Local maxima of the response normalised to
// [0, 1]: pixels no lower than their 8 neighbours (no wrap-around), the highest one's
// neighbours excluded so that its plateau counts once.
std::vector<float> DetectionReliability(const std::vector<cv::Mat>& features_fft,
                                        const std::vector<cv::Mat>& filter_fft);
// Second-highest local maximum over the highest of one response (see above), in [0, 1].
float SecondPeakRatio(const cv::Mat& response);

struct Peak {
    cv::Point2f displacement;  // cells, wrapped into [-size/2, size/2), sub-pixel (parabola)
    float value = 0.0f;        // response at the integer maximum
};
// The maximum of a response whose origin is at (0, 0), refined by a 1D parabola fit in x and
// in y through the neighbours (wrap-around).
Peak FindPeak(const cv::Mat& response);

// a <- (1 - rate) a + rate b, element-wise on every channel.
void Blend(std::vector<cv::Mat>& a, const std::vector<cv::Mat>& b, float rate);

}  // namespace rgbdbench::otr
