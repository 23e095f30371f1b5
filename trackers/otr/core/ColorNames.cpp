#include "ColorNames.h"

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace rgbdbench::otr {

ColorNamesTable ColorNamesTable::Load(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw std::runtime_error("colour-names table '" + path + "' cannot be opened");
    ColorNamesTable table;
    table.values_.resize(static_cast<size_t>(kRows) * kNames);
    std::string line;
    for (int r = 0; r < kRows; ++r) {
        if (!std::getline(in, line))
            throw std::runtime_error("colour-names table '" + path + "' ends at line " +
                                     std::to_string(r + 1) + ", expected " + std::to_string(kRows) +
                                     " rows");
        std::istringstream fields(line);
        for (int k = 0; k < kNames; ++k) {
            if (!(fields >> table.values_[static_cast<size_t>(r) * kNames + k]))
                throw std::runtime_error("colour-names table '" + path + "' line " +
                                         std::to_string(r + 1) + ": expected " +
                                         std::to_string(kNames) + " numbers");
        }
    }
    return table;
}

std::vector<cv::Mat> ColorNamesTable::Compute(const cv::Mat& rgb, int cell_px) const {
    if (rgb.type() != CV_8UC3) throw std::invalid_argument("ColorNamesTable: need CV_8UC3");
    const int rows = rgb.rows / cell_px, cols = rgb.cols / cell_px;
    std::vector<cv::Mat> out(kNames);
    for (auto& m : out) m = cv::Mat::zeros(rows, cols, CV_32F);
    const float norm = 1.0f / (cell_px * cell_px);
    for (int y = 0; y < rows * cell_px; ++y) {
        const uchar* p = rgb.ptr<uchar>(y);
        const int cy = y / cell_px;
        for (int x = 0; x < cols * cell_px; ++x) {
            const float* v = Row(p[3 * x], p[3 * x + 1], p[3 * x + 2]);
            const int cx = x / cell_px;
            for (int k = 0; k < kNames; ++k) out[k].ptr<float>(cy)[cx] += v[k] * norm;
        }
    }
    return out;
}

}  // namespace rgbdbench::otr
