#include "CorrelationFilter.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rgbdbench::otr {

cv::Mat GaussianLabel(cv::Size size, double sigma) {
    cv::Mat g(size, CV_32F);
    for (int y = 0; y < size.height; ++y) {
        const int dy = y <= size.height / 2 ? y : y - size.height;
        for (int x = 0; x < size.width; ++x) {
            const int dx = x <= size.width / 2 ? x : x - size.width;
            g.at<float>(y, x) =
                static_cast<float>(std::exp(-0.5 * (dx * dx + dy * dy) / (sigma * sigma)));
        }
    }
    return g;
}

cv::Mat HannWindow(cv::Size size) {
    cv::Mat w(size, CV_32F);
    auto hann = [](int i, int n) {
        return n <= 1 ? 1.0 : 0.5 * (1.0 - std::cos(2.0 * CV_PI * i / (n - 1)));
    };
    for (int y = 0; y < size.height; ++y)
        for (int x = 0; x < size.width; ++x)
            w.at<float>(y, x) = static_cast<float>(hann(y, size.height) * hann(x, size.width));
    return w;
}

namespace {

// a . conj(b)
cv::Mat MulConj(const cv::Mat& a, const cv::Mat& b) {
    cv::Mat out;
    cv::mulSpectrums(a, b, out, 0, true);
    return out;
}

// FFT(P . real(IFFT(spectrum))) * scale
cv::Mat ProjectOnMask(const cv::Mat& spectrum, const cv::Mat& mask, float scale) {
    cv::Mat spatial = InverseFftReal(spectrum);
    spatial = spatial.mul(mask, scale);
    return Fft(spatial);
}

}  // namespace

std::vector<cv::Mat> LearnConstrainedFilter(const std::vector<cv::Mat>& features_fft,
                                            const cv::Mat& label_fft, const cv::Mat& mask,
                                            const AdmmOptions& o) {
    if (features_fft.empty()) throw std::invalid_argument("LearnConstrainedFilter: no channels");
    if (mask.type() != CV_32F || mask.size() != label_fft.size())
        throw std::invalid_argument("LearnConstrainedFilter: mask must be CV_32F, label-sized");
    const int n = label_fft.rows * label_fft.cols;
    std::vector<cv::Mat> filters(features_fft.size());
    cv::Mat sxy, sxx(label_fft.size(), CV_32F), g(label_fft.size(), CV_32FC2),
        l(label_fft.size(), CV_32FC2);
    for (size_t d = 0; d < features_fft.size(); ++d) {
        const cv::Mat& f = features_fft[d];
        CV_Assert(f.type() == CV_32FC2 && f.size() == label_fft.size());
        sxy = MulConj(f, label_fft);
        const cv::Vec2f* fp = f.ptr<cv::Vec2f>();
        float* xx = sxx.ptr<float>();
        for (int i = 0; i < n; ++i) xx[i] = fp[i][0] * fp[i][0] + fp[i][1] * fp[i][1];

        // Start from the masked closed-form solution.
        cv::Mat h0(label_fft.size(), CV_32FC2);
        {
            const cv::Vec2f* s = sxy.ptr<cv::Vec2f>();
            cv::Vec2f* hp = h0.ptr<cv::Vec2f>();
            for (int i = 0; i < n; ++i) hp[i] = s[i] / (xx[i] + o.lambda);
        }
        cv::Mat h = ProjectOnMask(h0, mask, 1.0f);
        l.setTo(cv::Scalar::all(0));
        float mu = o.mu0;
        for (int it = 0; it < o.iterations; ++it) {
            const cv::Vec2f* s = sxy.ptr<cv::Vec2f>();
            const cv::Vec2f* hp = h.ptr<cv::Vec2f>();
            cv::Vec2f* gp = g.ptr<cv::Vec2f>();
            cv::Vec2f* lp = l.ptr<cv::Vec2f>();
            for (int i = 0; i < n; ++i) gp[i] = (s[i] + mu * hp[i] - lp[i]) / (xx[i] + mu);
            cv::Mat target(label_fft.size(), CV_32FC2);
            cv::Vec2f* tp = target.ptr<cv::Vec2f>();
            for (int i = 0; i < n; ++i) tp[i] = mu * gp[i] + lp[i];
            h = ProjectOnMask(target, mask, 1.0f / (o.lambda + mu));
            hp = h.ptr<cv::Vec2f>();
            for (int i = 0; i < n; ++i) lp[i] += mu * (gp[i] - hp[i]);
            mu = std::min(o.mu_max, o.beta * mu);
        }
        filters[d] = h;
    }
    return filters;
}

cv::Mat ChannelResponse(const cv::Mat& feature_fft, const cv::Mat& filter_fft) {
    return InverseFftReal(MulConj(feature_fft, filter_fft));
}

cv::Mat WeightedResponse(const std::vector<cv::Mat>& features_fft,
                         const std::vector<cv::Mat>& filter_fft,
                         const std::vector<float>& weights) {
    if (features_fft.size() != filter_fft.size() || weights.size() != filter_fft.size() ||
        features_fft.empty())
        throw std::invalid_argument("WeightedResponse: channel counts differ");
    cv::Mat sum = cv::Mat::zeros(features_fft[0].size(), CV_32FC2);
    for (size_t d = 0; d < features_fft.size(); ++d)
        cv::scaleAdd(MulConj(features_fft[d], filter_fft[d]), weights[d], sum, sum);
    return InverseFftReal(sum);
}

std::vector<float> ChannelReliability(const std::vector<cv::Mat>& features_fft,
                                      const std::vector<cv::Mat>& filter_fft) {
    std::vector<float> w(features_fft.size(), 0.0f);
    double total = 0.0;
    for (size_t d = 0; d < features_fft.size(); ++d) {
        double maxv = 0.0;
        cv::minMaxLoc(ChannelResponse(features_fft[d], filter_fft[d]), nullptr, &maxv);
        w[d] = static_cast<float>(std::max(0.0, maxv));
        total += w[d];
    }
    for (auto& v : w)
        v = total > 0 ? static_cast<float>(v / total) : 1.0f / static_cast<float>(w.size());
    return w;
}

float SecondPeakRatio(const cv::Mat& response) {
    CV_Assert(response.type() == CV_32F && !response.empty());
    double lo = 0, hi = 0;
    cv::Point top;
    cv::minMaxLoc(response, &lo, &hi, nullptr, &top);
    if (!(hi > lo)) return 0.0f;
    const int h = response.rows, w = response.cols;
    float second = 0.0f;  // normalised: (v - lo) / (hi - lo)
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            if (std::abs(y - top.y) <= 1 && std::abs(x - top.x) <= 1) continue;
            const float v = response.at<float>(y, x);
            bool local_max = true;
            for (int dy = -1; dy <= 1 && local_max; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    const int yy = y + dy, xx = x + dx;
                    if ((dy == 0 && dx == 0) || yy < 0 || xx < 0 || yy >= h || xx >= w) continue;
                    if (response.at<float>(yy, xx) > v) {
                        local_max = false;
                        break;
                    }
                }
            if (local_max) second = std::max(second, static_cast<float>((v - lo) / (hi - lo)));
        }
    return second;
}

std::vector<float> DetectionReliability(const std::vector<cv::Mat>& features_fft,
                                        const std::vector<cv::Mat>& filter_fft) {
    if (features_fft.size() != filter_fft.size())
        throw std::invalid_argument("DetectionReliability: channel counts differ");
    std::vector<float> r(features_fft.size(), 1.0f);
    for (size_t d = 0; d < features_fft.size(); ++d)
        r[d] =
            std::max(0.5f, 1.0f - SecondPeakRatio(ChannelResponse(features_fft[d], filter_fft[d])));
    return r;
}

Peak FindPeak(const cv::Mat& response) {
    CV_Assert(response.type() == CV_32F && !response.empty());
    cv::Point at;
    double maxv = 0.0;
    cv::minMaxLoc(response, nullptr, &maxv, nullptr, &at);
    const int h = response.rows, w = response.cols;
    auto value = [&](int y, int x) { return response.at<float>((y + h) % h, (x + w) % w); };
    auto parabola = [](float l, float c, float r) {
        const float den = 2.0f * (2.0f * c - l - r);
        return den > 1e-12f ? (r - l) / den : 0.0f;
    };
    float dx =
        w > 2 ? parabola(value(at.y, at.x - 1), value(at.y, at.x), value(at.y, at.x + 1)) : 0.0f;
    float dy =
        h > 2 ? parabola(value(at.y - 1, at.x), value(at.y, at.x), value(at.y + 1, at.x)) : 0.0f;
    float px = at.x + dx, py = at.y + dy;
    if (px >= w / 2.0f) px -= w;
    if (py >= h / 2.0f) py -= h;
    Peak p;
    p.displacement = {px, py};
    p.value = static_cast<float>(maxv);
    return p;
}

void Blend(std::vector<cv::Mat>& a, const std::vector<cv::Mat>& b, float rate) {
    if (a.size() != b.size()) throw std::invalid_argument("Blend: channel counts differ");
    for (size_t i = 0; i < a.size(); ++i) cv::addWeighted(a[i], 1.0 - rate, b[i], rate, 0.0, a[i]);
}

}  // namespace rgbdbench::otr
