#include "Segmentation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "Patch.h"

namespace rgbdbench::otr {

namespace {

void Normalise(std::vector<float>& h, float regulariser) {
    const double sum = std::accumulate(h.begin(), h.end(), 0.0);
    for (auto& v : h) v = (sum > 0 ? static_cast<float>(v / sum) : 0.0f) + regulariser;
    const double again = std::accumulate(h.begin(), h.end(), 0.0);
    for (auto& v : h) v = static_cast<float>(v / again);
}

void BlendInto(std::vector<float>& model, const std::vector<float>& sample, float rate) {
    for (size_t i = 0; i < model.size(); ++i) model[i] = (1 - rate) * model[i] + rate * sample[i];
}

// Epanechnikov weight of (x, y) for box: 1 - r^2, r the distance to the box's centre in units
// of radius x its half-sizes.
float Epanechnikov(float x, float y, const cv::Rect2f& box, float radius) {
    const float cx = box.x + box.width / 2, cy = box.y + box.height / 2;
    const float dx = (x - cx) / (radius * box.width / 2), dy = (y - cy) / (radius * box.height / 2);
    return std::max(0.0f, 1.0f - dx * dx - dy * dy);
}

// The authors' depth regularisers: a triangle at the foreground's mode, an even background.
void AddDepthRegularisers(std::vector<float>& fg, std::vector<float>& bg, float fg_peak,
                          float bg_total) {
    if (fg_peak <= 0 && bg_total <= 0) return;
    const int n = static_cast<int>(fg.size());
    const int mode = static_cast<int>(std::max_element(fg.begin(), fg.end()) - fg.begin());
    for (int i = 0; i < n; ++i) {
        fg[i] += fg_peak * (1.0f - static_cast<float>(std::abs(i - mode)) / n);
        bg[i] += bg_total / n;
    }
    Normalise(fg, 0.0f);
    Normalise(bg, 0.0f);
}

// Gaussian kernel of half-size h, sigma h/3, normalised to sum 1 without its centre; the centre
// is then centre_weight.
cv::Mat MrfKernel(int h, float centre_weight) {
    cv::Mat k(2 * h + 1, 2 * h + 1, CV_32F);
    const double s2 = std::pow(h / 3.0, 2);
    for (int y = -h; y <= h; ++y)
        for (int x = -h; x <= h; ++x)
            k.at<float>(y + h, x + h) = static_cast<float>(std::exp(-(x * x + y * y) / (2 * s2)));
    k.at<float>(h, h) = 0.0f;
    k /= cv::sum(k)[0];
    k.at<float>(h, h) = centre_weight;
    return k;
}

void NormalisePair(cv::Mat& a, cv::Mat& b) {
    cv::Mat s = a + b;
    cv::divide(a, s, a);
    cv::divide(b, s, b);
}

// Where a depth histogram peaks, in bins: the centroid of its mode's bin and the two beside it.
float PeakCentroid(const std::vector<float>& h) {
    const int mode = static_cast<int>(std::max_element(h.begin(), h.end()) - h.begin());
    double sum = 0, moment = 0;
    for (int i = std::max(0, mode - 1); i <= std::min(static_cast<int>(h.size()) - 1, mode + 1);
         ++i) {
        sum += h[i];
        moment += h[i] * static_cast<double>(i);
    }
    return sum > 0 ? static_cast<float>(moment / sum) : static_cast<float>(mode);
}

// h moved by shift bins (linear interpolation; what moves past either end stays in the end
// bin, which holds everything beyond it), its total kept.
void ShiftHistogram(std::vector<float>& h, float shift) {
    if (shift == 0) return;
    const int n = static_cast<int>(h.size());
    std::vector<float> out(h.size(), 0.0f);
    const int whole = static_cast<int>(std::floor(shift));
    const float frac = shift - static_cast<float>(whole);
    const auto at = [n](int j) { return std::clamp(j, 0, n - 1); };
    for (int i = 0; i < n; ++i) {
        out[at(i + whole)] += (1 - frac) * h[i];
        out[at(i + whole + 1)] += frac * h[i];
    }
    h = std::move(out);
}

}  // namespace

ColorDepthSegmenter::ColorDepthSegmenter(SegmentationOptions options) : options_(options) {
    if (options_.color_bins < 1 || options_.color_bins > 64 || options_.depth_bins < 1 ||
        options_.depth_bin_mm <= 0 || options_.area_px < 16)
        throw std::invalid_argument("ColorDepthSegmenter: bad bin counts or area");
    if (!(options_.class_prior_object > 0) || !(options_.class_prior_background > 0) ||
        !(options_.kernel_radius_half_sizes > 0) || options_.background_ring_box_sizes < 0 ||
        options_.depth_fg_peak_regulariser < 0 || options_.depth_bg_total_regulariser < 0 ||
        !(options_.depth_fg_max_motion_bins >= 0) ||
        !(options_.depth_fg_min_depth_fraction >= 0 && options_.depth_fg_min_depth_fraction <= 1))
        throw std::invalid_argument("ColorDepthSegmenter: class priors and kernel radius must be "
                                    "positive, ring, regularisers and the largest depth motion "
                                    "non-negative, the depth fraction in [0, 1]");
}

float ColorDepthSegmenter::Kernel(float x, float y, const cv::Rect2f& box) const {
    return Epanechnikov(x, y, box, options_.kernel_radius_half_sizes);
}

cv::Mat ColorDepthSegmenter::ColorBins(const cv::Mat& rgb) const {
    cv::Mat hsv;
    cv::cvtColor(rgb, hsv, cv::COLOR_RGB2HSV);  // H 0..179, S and V 0..255
    const int n = options_.color_bins;
    cv::Mat bins(rgb.size(), CV_32S);
    for (int y = 0; y < hsv.rows; ++y) {
        const uchar* p = hsv.ptr<uchar>(y);
        int* b = bins.ptr<int>(y);
        for (int x = 0; x < hsv.cols; ++x) {
            const int h = std::min(n - 1, p[3 * x] * n / 180);
            const int s = p[3 * x + 1] * n / 256, v = p[3 * x + 2] * n / 256;
            b[x] = h + n * (s + n * v);
        }
    }
    return bins;
}

ColorDepthSegmenter::Histograms ColorDepthSegmenter::Extract(const cv::Mat& rgb,
                                                             const cv::Mat& depth,
                                                             const cv::Rect2f& box,
                                                             int depth_peak_bin,
                                                             const cv::Mat& mask) const {
    const int nc = options_.color_bins * options_.color_bins * options_.color_bins;
    Histograms h;
    h.color_fg.assign(nc, 0.0f);
    h.color_bg.assign(nc, 0.0f);
    h.depth_fg.assign(options_.depth_bins, 0.0f);
    h.depth_bg.assign(options_.depth_bins, 0.0f);
    const cv::Mat bins = ColorBins(rgb);
    const bool with_depth = !depth.empty();
    // The background colour's ring: the box grown by ring x its size on every side.
    const float ring = options_.background_ring_box_sizes;
    const cv::Rect2f outer =
        ring > 0 ? cv::Rect2f(box.x - ring * box.width, box.y - ring * box.height,
                              box.width * (1 + 2 * ring), box.height * (1 + 2 * ring))
                 : cv::Rect2f(0, 0, static_cast<float>(rgb.cols), static_cast<float>(rgb.rows));
    // The foreground from the mask when it has any weight inside the box, else from the box.
    bool from_mask = options_.foreground_from_mask && !mask.empty();
    if (from_mask) {
        CV_Assert(mask.size() == rgb.size() && mask.type() == CV_8U);
        double weight = 0;
        for (int y = 0; y < rgb.rows && weight <= 0; ++y)
            for (int x = 0; x < rgb.cols; ++x)
                if (mask.at<uchar>(y, x) != 0 && box.contains(cv::Point2f(x + 0.5f, y + 0.5f)))
                    weight += Kernel(x + 0.5f, y + 0.5f, box);
        from_mask = weight > 0;
    }
    long target_pixels = 0, target_depth_pixels = 0;
    for (int y = 0; y < rgb.rows; ++y) {
        const int* b = bins.ptr<int>(y);
        const uint16_t* d = with_depth ? depth.ptr<uint16_t>(y) : nullptr;
        const uchar* m = from_mask ? mask.ptr<uchar>(y) : nullptr;
        for (int x = 0; x < rgb.cols; ++x) {
            const cv::Point2f centre(x + 0.5f, y + 0.5f);
            const bool inside = box.contains(centre);
            const bool target = inside && (m == nullptr || m[x] != 0);
            const float w = target ? Kernel(centre.x, centre.y, box) : 0.0f;
            if (target) {
                h.color_fg[b[x]] += w;
                ++target_pixels;
                if (d != nullptr && d[x] >= options_.depth_min_mm) ++target_depth_pixels;
            } else if (!inside && outer.contains(centre)) h.color_bg[b[x]] += 1.0f;
            // Missing depth goes into no bin at all (never into bin 0).
            if (d != nullptr && d[x] >= options_.depth_min_mm) {
                const DepthBin bin = DepthBinOf(d[x]);
                std::vector<float>* into = target ? &h.depth_fg : (!inside ? &h.depth_bg : nullptr);
                if (into != nullptr) {
                    const float count = target && m == nullptr ? w : 1.0f;
                    (*into)[bin.lower] += (1 - bin.upper_weight) * count;
                    (*into)[bin.upper] += bin.upper_weight * count;
                }
            }
        }
    }
    h.fg_depth_valid_fraction =
        target_pixels > 0 ? static_cast<double>(target_depth_pixels) / target_pixels : 0.0;
    if (with_depth) {
        // Keep the foreground depth histogram to the mode near the previous foreground peak.
        const int peak =
            depth_peak_bin >= 0
                ? depth_peak_bin
                : static_cast<int>(std::max_element(h.depth_fg.begin(), h.depth_fg.end()) -
                                   h.depth_fg.begin());
        const float s = options_.depth_fg_window_sigma_bins;
        for (int i = 0; i < options_.depth_bins; ++i)
            h.depth_fg[i] *= std::exp(-0.5f * (i - peak) * (i - peak) / (s * s));
    }
    const float reg = options_.histogram_regulariser;
    Normalise(h.color_fg, reg);
    Normalise(h.color_bg, reg);
    Normalise(h.depth_fg, reg);
    Normalise(h.depth_bg, reg);
    if (with_depth)
        AddDepthRegularisers(h.depth_fg, h.depth_bg, options_.depth_fg_peak_regulariser,
                             options_.depth_bg_total_regulariser);
    return h;
}

void ColorDepthSegmenter::Init(const cv::Mat& rgb, const cv::Mat& depth, const cv::Rect2f& box) {
    Histograms h = Extract(rgb, depth, box, -1, cv::Mat());
    color_fg_ = std::move(h.color_fg);
    color_bg_ = std::move(h.color_bg);
    depth_fg_ = std::move(h.depth_fg);
    depth_bg_ = std::move(h.depth_bg);
    has_depth_model_ = !depth.empty();
    ForgetDepthMotion();
    if (!options_.foreground_from_mask) return;
    // As the authors' initialisation: segment with the box's histograms, then take the
    // foreground's again from the mask (the background's do not change).
    const SegmentationResult first = Segment(rgb, depth, box);
    Histograms refined = Extract(rgb, depth, box, -1, first.mask);
    color_fg_ = std::move(refined.color_fg);
    if (has_depth_model_) depth_fg_ = std::move(refined.depth_fg);
}

void ColorDepthSegmenter::RestartDepth(const cv::Mat& rgb, const cv::Mat& depth,
                                       const cv::Rect2f& box) {
    if (color_fg_.empty()) return Init(rgb, depth, box);
    Histograms h = Extract(rgb, depth, box, -1, cv::Mat());
    depth_fg_ = std::move(h.depth_fg);
    depth_bg_ = std::move(h.depth_bg);
    has_depth_model_ = !depth.empty();
    ForgetDepthMotion();
}

void ColorDepthSegmenter::Update(const cv::Mat& rgb, const cv::Mat& depth, const cv::Rect2f& box,
                                 const cv::Mat& mask) {
    if (color_fg_.empty()) throw std::logic_error("ColorDepthSegmenter::Update before Init");
    const int peak = has_depth_model_
                         ? static_cast<int>(std::max_element(depth_fg_.begin(), depth_fg_.end()) -
                                            depth_fg_.begin())
                         : -1;
    Histograms h = Extract(rgb, depth, box, peak, mask);
    BlendInto(color_fg_, h.color_fg, options_.color_learning_rate);
    BlendInto(color_bg_, h.color_bg, options_.color_learning_rate);
    if (!depth.empty()) {
        if (has_depth_model_) {
            BlendInto(depth_fg_, h.depth_fg, options_.depth_fg_learning_rate);
            BlendInto(depth_bg_, h.depth_bg, options_.depth_bg_learning_rate);
            if (options_.depth_fg_follows_motion) {
                if (h.fg_depth_valid_fraction < options_.depth_fg_min_depth_fraction) {
                    ForgetDepthMotion();  // no measurement: start again at the next one
                } else {
                    const float at = PeakCentroid(h.depth_fg);
                    const float change = fg_peak_bin_ >= 0 ? at - fg_peak_bin_ : 0.0f;
                    fg_peak_motion_bins_ = std::abs(change) > options_.depth_fg_max_motion_bins
                                               ? 0.0f
                                               : 0.5f * fg_peak_motion_bins_ + 0.5f * change;
                    fg_peak_bin_ = at;
                }
                ShiftHistogram(depth_fg_, fg_peak_motion_bins_);
            }
        } else {
            depth_fg_ = h.depth_fg;
            depth_bg_ = h.depth_bg;
            has_depth_model_ = true;
        }
    }
}

ColorDepthSegmenter::DepthBin ColorDepthSegmenter::DepthBinOf(uint16_t depth) const {
    const int last = options_.depth_bins - 1;
    if (!options_.depth_soft_bins) {
        const int bin = std::min(last, static_cast<int>(depth / options_.depth_bin_mm));
        return {bin, bin, 0.0f};
    }
    // Bin i's centre is (i + 0.5) bin widths; beyond the first and last centres, one bin.
    const float u = depth / options_.depth_bin_mm - 0.5f;
    if (u <= 0) return {0, 0, 0.0f};
    if (u >= last) return {last, last, 0.0f};
    const int lower = static_cast<int>(u);
    return {lower, lower + 1, u - lower};
}

cv::Mat ColorDepthSegmenter::DepthPrior(const cv::Mat& depth) const {
    if (depth.empty() || !options_.use_depth || !has_depth_model_)
        return cv::Mat(depth.empty() ? cv::Size(1, 1) : depth.size(), CV_32F, cv::Scalar(0.5));
    cv::Mat p(depth.size(), CV_32F);
    for (int y = 0; y < depth.rows; ++y) {
        const uint16_t* d = depth.ptr<uint16_t>(y);
        float* q = p.ptr<float>(y);
        for (int x = 0; x < depth.cols; ++x) {
            if (d[x] < options_.depth_min_mm) {
                q[x] = 0.0f;
                continue;
            }
            const DepthBin bin = DepthBinOf(d[x]);
            const float up = bin.upper_weight;
            const float fg = (1 - up) * depth_fg_[bin.lower] + up * depth_fg_[bin.upper];
            const float bg = (1 - up) * depth_bg_[bin.lower] + up * depth_bg_[bin.upper];
            q[x] = fg / (fg + bg);
        }
    }
    return p;
}

cv::Mat ColorDepthSegmenter::LocationPrior(cv::Size size, const cv::Rect2f& box) const {
    cv::Mat p(size, CV_32F);
    for (int y = 0; y < size.height; ++y)
        for (int x = 0; x < size.width; ++x)
            p.at<float>(y, x) =
                std::clamp(Kernel(x + 0.5f, y + 0.5f, box), options_.location_prior_min,
                           options_.location_prior_max);
    return p;
}

void ColorDepthSegmenter::ColorPosteriors(const cv::Mat& rgb, const cv::Mat& prior_o,
                                          const cv::Mat& prior_b, cv::Mat& prob_o,
                                          cv::Mat& prob_b) const {
    if (color_fg_.empty()) throw std::logic_error("ColorDepthSegmenter: segmenting before Init");
    CV_Assert(prior_o.size() == rgb.size() && prior_b.size() == rgb.size() &&
              prior_o.type() == CV_32F && prior_b.type() == CV_32F);
    const float tiny = std::numeric_limits<float>::epsilon();
    const float p_o = options_.class_prior_object, p_b = options_.class_prior_background;
    const cv::Mat bins = ColorBins(rgb);
    prob_o.create(rgb.size(), CV_32F);
    prob_b.create(rgb.size(), CV_32F);
    for (int y = 0; y < rgb.rows; ++y)
        for (int x = 0; x < rgb.cols; ++x) {
            const int b = bins.at<int>(y, x);
            const float o = p_o * color_fg_[b] * prior_o.at<float>(y, x) + tiny;
            const float g = p_b * color_bg_[b] * prior_b.at<float>(y, x) + tiny;
            prob_o.at<float>(y, x) = o / (o + g);
            prob_b.at<float>(y, x) = g / (o + g);
        }
}

cv::Mat ColorDepthSegmenter::ColorPosterior(const cv::Mat& rgb, const cv::Mat& prior_o,
                                            const cv::Mat& prior_b) const {
    cv::Mat prob_o, prob_b;
    ColorPosteriors(rgb, prior_o, prior_b, prob_o, prob_b);
    return prob_o;
}

SegmentationResult ColorDepthSegmenter::Segment(const cv::Mat& rgb, const cv::Mat& depth,
                                                const cv::Rect2f& box) const {
    if (color_fg_.empty()) throw std::logic_error("ColorDepthSegmenter::Segment before Init");
    // Work on a copy of about area_px pixels.
    const double factor =
        std::min(1.0, std::sqrt(options_.area_px / (static_cast<double>(rgb.cols) * rgb.rows)));
    const cv::Size small(std::max(4, static_cast<int>(rgb.cols * factor)),
                         std::max(4, static_cast<int>(rgb.rows * factor)));
    const float fx = static_cast<float>(small.width) / rgb.cols;
    const float fy = static_cast<float>(small.height) / rgb.rows;
    const cv::Rect2f sbox(box.x * fx, box.y * fy, box.width * fx, box.height * fy);
    cv::Mat srgb, sdepth;
    cv::resize(rgb, srgb, small, 0, 0, cv::INTER_AREA);
    if (!depth.empty()) cv::resize(depth, sdepth, small, 0, 0, cv::INTER_NEAREST);

    const cv::Mat loc = LocationPrior(small, sbox);
    cv::Mat prior_o = loc.clone(), prior_b = 1.0f - loc;
    if (!sdepth.empty() && options_.use_depth && has_depth_model_) {
        const cv::Mat pd = DepthPrior(sdepth);
        prior_o = pd.mul(loc);
        prior_b = (1.0f - pd).mul(1.0f - loc);
    }
    const float tiny = std::numeric_limits<float>::epsilon();
    prior_o += tiny;
    prior_b += tiny;
    NormalisePair(prior_o, prior_b);

    // Colour likelihoods and their Bayes posterior.
    cv::Mat prob_o, prob_b;
    ColorPosteriors(srgb, prior_o, prior_b, prob_o, prob_b);

    // Kristan et al.: alternate smoothing of the priors and of the posteriors.
    const int hsize = std::max(1, static_cast<int>(std::lround(small.width * 3.0 / 50.0)));
    const cv::Mat lambda = MrfKernel(hsize, 0.0f), lambda2 = MrfKernel(hsize, 1.0f);
    cv::Mat s_o, s_b, ssum_o, ssum_b, q_o, q_b, qsum_o, qsum_b, log_o, log_b;
    double log_like = std::numeric_limits<double>::max();
    for (int it = 0; it < options_.mrf_max_iterations; ++it) {
        const cv::Mat p_io = prior_o.mul(prob_o) + tiny, p_ib = prior_b.mul(prob_b) + tiny;
        cv::filter2D(prior_o, s_o, -1, lambda, cv::Point(-1, -1), 0, cv::BORDER_REFLECT);
        cv::filter2D(prior_b, s_b, -1, lambda, cv::Point(-1, -1), 0, cv::BORDER_REFLECT);
        s_o = s_o.mul(prior_o);
        s_b = s_b.mul(prior_b);
        NormalisePair(s_o, s_b);
        cv::filter2D(s_o, ssum_o, -1, lambda2, cv::Point(-1, -1), 0, cv::BORDER_REFLECT);
        cv::filter2D(s_b, ssum_b, -1, lambda2, cv::Point(-1, -1), 0, cv::BORDER_REFLECT);
        cv::filter2D(p_io, q_o, -1, lambda, cv::Point(-1, -1), 0, cv::BORDER_REFLECT);
        cv::filter2D(p_ib, q_b, -1, lambda, cv::Point(-1, -1), 0, cv::BORDER_REFLECT);
        q_o = q_o.mul(p_io);
        q_b = q_b.mul(p_ib);
        NormalisePair(q_o, q_b);
        cv::filter2D(q_o, qsum_o, -1, lambda2, cv::Point(-1, -1), 0, cv::BORDER_REFLECT);
        cv::filter2D(q_b, qsum_b, -1, lambda2, cv::Point(-1, -1), 0, cv::BORDER_REFLECT);
        prior_o = (qsum_o + ssum_o) * 0.25f;
        prior_b = (qsum_b + ssum_b) * 0.25f;
        NormalisePair(prior_o, prior_b);
        cv::log(qsum_o + tiny, log_o);
        cv::log(qsum_b + tiny, log_b);
        const double ll = -cv::sum(log_o + log_b)[0] / (2.0 * small.area());
        if (std::abs(log_like - ll) < options_.mrf_convergence) break;
        log_like = ll;
    }
    cv::Mat fg = qsum_o.clone();
    NormalisePair(fg, qsum_b);
    SegmentationResult result;
    cv::resize(fg, result.foreground, rgb.size(), 0, 0, cv::INTER_LINEAR);
    if (!depth.empty() && options_.use_depth && has_depth_model_)  // missing depth: never target
        result.foreground.setTo(0.0f, depth < options_.depth_min_mm);
    double maxv = 0.0;
    cv::minMaxLoc(result.foreground, nullptr, &maxv);
    result.mask = result.foreground > 0.5 * maxv;
    result.mask /= 255;
    if (maxv <= 0) result.mask.setTo(0);
    const cv::Rect ibox = BoxPixels(box, rgb.size());
    const double area = std::max(1.0f, box.area());
    result.box_area_ratio =
        ibox.area() > 0 ? static_cast<float>(cv::countNonZero(result.mask(ibox)) / area) : 0.0f;
    return result;
}

}  // namespace rgbdbench::otr
