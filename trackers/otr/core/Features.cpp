#include "Features.h"

#include <algorithm>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace rgbdbench::otr {

FeatureExtractor::FeatureExtractor(FeatureOptions options,
                                   std::shared_ptr<const ColorNamesTable> table)
    : options_(options), table_(std::move(table)) {
    if (options_.cell_px < 1) throw std::invalid_argument("FeatureExtractor: cell_px < 1");
}

int FeatureExtractor::ChannelCount(bool with_depth) const {
    FhogOptions hog;
    return (options_.use_hog ? hog.orientations : 0) +
           (HasColorNames() ? ColorNamesTable::kNames : 0) + (options_.use_gray ? 1 : 0) +
           (options_.use_depth && with_depth ? 1 : 0);
}

namespace {

// Cell average of a CV_32F map.
cv::Mat CellAverage(const cv::Mat& values, int cell) {
    const int rows = values.rows / cell, cols = values.cols / cell;
    cv::Mat out;
    cv::resize(values(cv::Rect(0, 0, cols * cell, rows * cell)), out, cv::Size(cols, rows), 0, 0,
               cv::INTER_AREA);
    return out;
}

}  // namespace

std::vector<cv::Mat> FeatureExtractor::Extract(const cv::Mat& rgb, const cv::Mat& depth) const {
    if (rgb.type() != CV_8UC3) throw std::invalid_argument("FeatureExtractor: rgb must be CV_8UC3");
    const int cell = options_.cell_px;
    std::vector<cv::Mat> channels;
    channels.reserve(static_cast<size_t>(ChannelCount(!depth.empty())));
    if (options_.use_hog) {
        FhogOptions hog;
        hog.cell_px = cell;
        for (auto& m : ComputeFhog(rgb, hog)) channels.push_back(std::move(m));
    }
    if (HasColorNames())
        for (auto& m : table_->Compute(rgb, cell)) channels.push_back(std::move(m));
    if (options_.use_gray) {
        cv::Mat gray, grayf;
        cv::cvtColor(rgb, gray, cv::COLOR_RGB2GRAY);
        gray.convertTo(grayf, CV_32F, 1.0 / 255.0, -0.5);
        channels.push_back(CellAverage(grayf, cell));
    }
    if (options_.use_depth && !depth.empty()) {
        if (depth.type() != CV_16UC1 || depth.size() != rgb.size())
            throw std::invalid_argument("FeatureExtractor: depth must be CV_16UC1 like rgb");
        const uint16_t centre = depth.at<uint16_t>(depth.rows / 2, depth.cols / 2);
        cv::Mat d(depth.size(), CV_32F);
        for (int y = 0; y < depth.rows; ++y) {
            const uint16_t* p = depth.ptr<uint16_t>(y);
            float* q = d.ptr<float>(y);
            for (int x = 0; x < depth.cols; ++x)
                q[x] =
                    (p[x] == 0 || centre == 0)
                        ? 0.0f
                        : std::clamp((static_cast<float>(p[x]) - centre) / options_.depth_range_mm,
                                     -0.5f, 0.5f);
        }
        channels.push_back(CellAverage(d, cell));
    }
    if (channels.empty()) throw std::invalid_argument("FeatureExtractor: no channel enabled");
    return channels;
}

}  // namespace rgbdbench::otr
