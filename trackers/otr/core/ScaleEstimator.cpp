#include "ScaleEstimator.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "Fhog.h"
#include "Patch.h"

namespace rgbdbench::otr {

ScaleEstimator::ScaleEstimator(ScaleOptions options) : options_(options) {
    const int n = options_.scales;
    if (n < 1 || options_.step <= 1.0f)
        throw std::invalid_argument("ScaleEstimator: scales >= 1 and step > 1");
    const double sigma = n / std::sqrt(33.0) * options_.sigma_factor;
    cv::Mat label(1, n, CV_32F);
    for (int i = 0; i < n; ++i) {
        const int k = i - (n - 1) / 2;
        factors_.push_back(std::pow(options_.step, static_cast<float>(-k)));
        // The label peaks at the middle column, the one sampled at the current scale.
        label.at<float>(0, i) = static_cast<float>(std::exp(-0.5 * k * k / (sigma * sigma)));
        window_.push_back(
            n <= 1 ? 1.0f : static_cast<float>(0.5 * (1 - std::cos(2 * CV_PI * i / (n - 1)))));
    }
    // Column i samples at scale factor factors_[i], from large to small.
    cv::dft(label, label_fft_, cv::DFT_COMPLEX_OUTPUT | cv::DFT_ROWS);
}

cv::Mat ScaleEstimator::Samples(const cv::Mat& image, cv::Point2f centre, float scale) const {
    cv::Mat samples;
    FhogOptions hog;
    hog.cell_px = options_.cell_px;
    hog.insensitive_and_texture = options_.all_hog_channels;
    for (size_t i = 0; i < factors_.size(); ++i) {
        const float s = scale * factors_[i];
        const cv::Size2f region(base_size_px_.width * s, base_size_px_.height * s);
        cv::Mat patch;
        if (options_.linear_resampling) {
            const cv::Mat cut =
                ExtractPatch(image, centre, region, PatchRect(centre, region).size());
            cv::resize(cut, patch, model_size_, 0, 0, cv::INTER_LINEAR);
        } else {
            patch = ExtractPatch(image, centre, region, model_size_);
        }
        const std::vector<cv::Mat> hogs = ComputeFhog(patch, hog);
        const int rows = hogs[0].rows, cols = hogs[0].cols;
        const int ring = options_.interior_cells && rows >= 3 && cols >= 3 ? 1 : 0;
        if (samples.empty())
            samples.create(static_cast<int>(hogs.size()) * (rows - 2 * ring) * (cols - 2 * ring),
                           static_cast<int>(factors_.size()), CV_32F);
        // Column i: every cell (or every interior cell) of every channel, windowed.
        const size_t step = samples.step1();
        float* column = samples.ptr<float>() + i;
        for (const auto& m : hogs)
            for (int y = ring; y < rows - ring; ++y) {
                const float* row = m.ptr<float>(y);
                for (int x = ring; x < cols - ring; ++x, column += step)
                    *column = row[x] * window_[i];
            }
    }
    return samples;
}

void ScaleEstimator::Learn(const cv::Mat& samples, cv::Mat& num, cv::Mat& den) const {
    cv::Mat xf;
    cv::dft(samples, xf, cv::DFT_COMPLEX_OUTPUT | cv::DFT_ROWS);
    num.create(xf.size(), CV_32FC2);
    den = cv::Mat::zeros(1, xf.cols, CV_32F);
    const cv::Vec2f* y = label_fft_.ptr<cv::Vec2f>();
    for (int r = 0; r < xf.rows; ++r) {
        const cv::Vec2f* x = xf.ptr<cv::Vec2f>(r);
        cv::Vec2f* o = num.ptr<cv::Vec2f>(r);
        float* d = den.ptr<float>();
        for (int c = 0; c < xf.cols; ++c) {
            // y . conj(x)
            o[c] = {y[c][0] * x[c][0] + y[c][1] * x[c][1], y[c][1] * x[c][0] - y[c][0] * x[c][1]};
            d[c] += x[c][0] * x[c][0] + x[c][1] * x[c][1];
        }
    }
}

void ScaleEstimator::Init(const cv::Mat& image, cv::Point2f centre, cv::Size2f base_size_px,
                          float scale, float template_side_px) {
    base_size_px_ = base_size_px;
    const int smallest = options_.cell_px * 2;
    if (options_.square_model) {
        const float side = template_side_px > 0
                               ? template_side_px
                               : std::sqrt(base_size_px.width * base_size_px.height);
        const float f = side * side > options_.model_max_area_px
                            ? std::sqrt(options_.model_max_area_px) / side
                            : 1.0f;
        const int s = std::max(smallest, static_cast<int>(std::floor(side * f)));
        model_size_ = cv::Size(s, s);
    } else {
        const float area = base_size_px.width * base_size_px.height;
        const float f =
            area > options_.model_max_area_px ? std::sqrt(options_.model_max_area_px / area) : 1.0f;
        model_size_ = cv::Size(std::max(smallest, static_cast<int>(base_size_px.width * f)),
                               std::max(smallest, static_cast<int>(base_size_px.height * f)));
    }
    Learn(Samples(image, centre, scale), num_, den_);
}

float ScaleEstimator::Estimate(const cv::Mat& image, cv::Point2f centre, float scale,
                               cv::Mat* samples) const {
    if (num_.empty()) throw std::logic_error("ScaleEstimator::Estimate before Init");
    const cv::Mat x = Samples(image, centre, scale);
    if (samples != nullptr) *samples = x;
    cv::Mat xf;
    cv::dft(x, xf, cv::DFT_COMPLEX_OUTPUT | cv::DFT_ROWS);
    // sum over dimensions of num . x, divided by den + lambda.
    cv::Mat sum = cv::Mat::zeros(1, xf.cols, CV_32FC2);
    cv::Vec2f* s = sum.ptr<cv::Vec2f>();
    for (int r = 0; r < xf.rows; ++r) {
        const cv::Vec2f* x = xf.ptr<cv::Vec2f>(r);
        const cv::Vec2f* a = num_.ptr<cv::Vec2f>(r);
        for (int c = 0; c < xf.cols; ++c)
            s[c] += cv::Vec2f(a[c][0] * x[c][0] - a[c][1] * x[c][1],
                              a[c][0] * x[c][1] + a[c][1] * x[c][0]);
    }
    const float* d = den_.ptr<float>();
    for (int c = 0; c < xf.cols; ++c) s[c] /= (d[c] + options_.lambda);
    cv::Mat response;
    cv::idft(sum, response, cv::DFT_SCALE | cv::DFT_REAL_OUTPUT | cv::DFT_ROWS);
    cv::Point at;
    cv::minMaxLoc(response, nullptr, nullptr, nullptr, &at);
    return factors_[static_cast<size_t>(at.x)];
}

void ScaleEstimator::Update(const cv::Mat& image, cv::Point2f centre, float scale,
                            const cv::Mat* samples) {
    cv::Mat num, den;
    Learn(samples != nullptr && !samples->empty() ? *samples : Samples(image, centre, scale), num,
          den);
    const float r = options_.learning_rate;
    cv::addWeighted(num_, 1 - r, num, r, 0, num_);
    cv::addWeighted(den_, 1 - r, den, r, 0, den_);
}

}  // namespace rgbdbench::otr
