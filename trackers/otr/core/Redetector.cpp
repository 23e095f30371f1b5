#include "Redetector.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "Patch.h"

namespace rgbdbench::otr {

Redetector::Redetector(RedetectionOptions options) : options_(options) {
    if (!(options_.growth >= 1) || !(options_.max_factor >= 1))
        throw std::invalid_argument("Redetector: growth and max_factor must be >= 1");
}

float Redetector::SearchFactor(int lost_frames) const {
    return std::min(options_.max_factor,
                    std::pow(options_.growth, static_cast<float>(std::max(0, lost_frames))));
}

int Redetector::RegionMapSide(int map_side, float factor) {
    int side = std::max(map_side, static_cast<int>(std::lround(map_side * factor)));
    side += (side - map_side) % 2;
    return side;
}

SearchRegion Redetector::RegionInImage(cv::Point2f centre_px, float template_side_px, int map_side,
                                       float factor, cv::Size image) {
    const float half = template_side_px * std::max(1.0f, factor) / 2;
    const float x0 = std::max(0.0f, centre_px.x - half);
    const float y0 = std::max(0.0f, centre_px.y - half);
    const float x1 = std::min(static_cast<float>(image.width), centre_px.x + half);
    const float y1 = std::min(static_cast<float>(image.height), centre_px.y + half);
    const float px_per_cell = template_side_px / static_cast<float>(map_side);
    auto cells = [&](float extent_px) {
        int n = std::max(map_side, static_cast<int>(std::ceil(extent_px / px_per_cell - 1e-3f)));
        return n + (n - map_side) % 2;
    };
    const cv::Size map(cells(x1 - x0), cells(y1 - y0));
    const cv::Size2f size(map.width * px_per_cell, map.height * px_per_cell);
    // Centred on the clip, then moved back inside the image where rounding up (or the
    // template's minimum) made it stick out: border replicas are not worth searching.
    auto place = [](float c, float extent, float limit) {
        return extent >= limit ? limit / 2 : std::clamp(c, extent / 2, limit - extent / 2);
    };
    const cv::Point2f clip_centre =
        x1 > x0 && y1 > y0 ? cv::Point2f((x0 + x1) / 2, (y0 + y1) / 2) : centre_px;
    return SearchRegion{cv::Point2f(place(clip_centre.x, size.width, image.width),
                                    place(clip_centre.y, size.height, image.height)),
                        size, map};
}

std::vector<cv::Mat> ZeroPadFilter(const std::vector<cv::Mat>& filter_fft, cv::Size region) {
    std::vector<cv::Mat> padded(filter_fft.size());
    for (size_t d = 0; d < filter_fft.size(); ++d) {
        const cv::Size map = filter_fft[d].size();
        const int mx = region.width - map.width, my = region.height - map.height;
        if (mx < 0 || my < 0 || mx % 2 != 0 || my % 2 != 0)
            throw std::invalid_argument("ZeroPadFilter: region " + std::to_string(region.width) +
                                        "x" + std::to_string(region.height) +
                                        " must exceed the filter's " + std::to_string(map.width) +
                                        "x" + std::to_string(map.height) + " by even margins");
        // The learnt filter's support is the target box around the map's centre (the mask
        // constraint), so placing the map in the middle of the region keeps it centred there.
        cv::Mat p = cv::Mat::zeros(region, CV_32F);
        InverseFftReal(filter_fft[d]).copyTo(p(cv::Rect(mx / 2, my / 2, map.width, map.height)));
        padded[d] = Fft(p);
    }
    return padded;
}

const std::vector<cv::Mat>& Redetector::Padded(std::size_t slot, const FilterModel& model,
                                               cv::Size region) {
    if (region != padded_size_) {
        padded_.clear();
        padded_size_ = region;
    }
    if (padded_.size() <= slot) padded_.resize(slot + 1);
    if (padded_[slot].empty()) padded_[slot] = ZeroPadFilter(model.spectra, region);
    return padded_[slot];
}

FilterChoice Redetector::Search(const std::vector<cv::Mat>& region_fft, const FilterModel& current,
                                const ViewSnapshots* snapshots, float current_typical) {
    if (region_fft.empty()) throw std::invalid_argument("Redetector::Search: no channels");
    const cv::Size region = region_fft[0].size();
    const std::vector<float> uniform(region_fft.size(),
                                     1.0f / static_cast<float>(region_fft.size()));
    auto peak_of = [&](std::size_t slot, const FilterModel& m, const std::vector<float>& w) {
        return FindPeak(WeightedResponse(region_fft, Padded(slot, m, region),
                                         options_.uniform_channel_weights ? uniform : w));
    };
    const std::size_t n = snapshots == nullptr ? 0 : snapshots->Size();
    FilterChoice best;
    // With adoption_moves the current filter's view is in no snapshot (an adopted one left the
    // set): it is always tried, or a target lost soon after a snapshot found it (before a copy
    // was kept at the loss) would be searched for without the filter that found it.
    const bool moved_out = snapshots != nullptr && snapshots->Options().adoption_moves;
    const bool try_current = !(options_.snapshots_only && n > 0) || moved_out;
    if (try_current) best.peak = peak_of(0, current, current.weights);
    for (std::size_t i = 0; i < n; ++i) {
        Peak p = peak_of(i + 1, (*snapshots)[i].model, snapshots->WeightsOf(i, current));
        p.value = snapshots->InCurrentUnits(static_cast<int>(i), p.value, current_typical);
        if ((!try_current && i == 0) || p.value > best.peak.value) {
            best.index = static_cast<int>(i);
            best.peak = p;
        }
    }
    return best;
}

std::optional<float> MedianDepthMm(const cv::Mat& depth, const cv::Rect2f& box, float min_mm,
                                   const cv::Mat& mask) {
    if (depth.empty()) return std::nullopt;
    CV_Assert(depth.type() == CV_16UC1);
    CV_Assert(mask.empty() || (mask.type() == CV_8UC1 && mask.size() == depth.size()));
    const cv::Rect r = BoxPixels(box, depth.size());
    std::vector<uint16_t> valid;
    valid.reserve(static_cast<size_t>(std::max(0, r.area())));
    for (int y = r.y; y < r.y + r.height; ++y) {
        const uint16_t* row = depth.ptr<uint16_t>(y);
        const uchar* m = mask.empty() ? nullptr : mask.ptr<uchar>(y);
        for (int x = r.x; x < r.x + r.width; ++x)
            if ((m == nullptr || m[x] != 0) && row[x] > 0 && row[x] >= min_mm)
                valid.push_back(row[x]);
    }
    if (valid.empty()) return std::nullopt;
    const auto mid = valid.begin() + static_cast<std::ptrdiff_t>(valid.size() / 2);
    std::nth_element(valid.begin(), mid, valid.end());
    return static_cast<float>(*mid);
}

std::optional<float> DepthRatioScale(std::optional<float> d0_mm, std::optional<float> dt_mm) {
    if (!d0_mm || !dt_mm || !(*d0_mm > 0) || !(*dt_mm > 0)) return std::nullopt;
    return *d0_mm / *dt_mm;
}

}  // namespace rgbdbench::otr
