// Colour names (van de Weijer et al., TIP 2009): a 32768 x 10 lookup table from quantised RGB
// to the probabilities of 10 colour names, as text (w2crs.txt: one row of 10 numbers per colour,
// row (R>>3) + 32*(G>>3) + 1024*(B>>3)). data/colornames/w2crs.txt is compiled into the library
// at build time (Embedded); Load reads another table from a file.
#pragma once

#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace rgbdbench::otr {

class ColorNamesTable {
public:
    static constexpr int kRows = 32768;
    static constexpr int kNames = 10;

    // Reads the table. Throws std::runtime_error naming the file and line on any problem.
    static ColorNamesTable Load(const std::string& path);
    // data/colornames/w2crs.txt as the build read it (with Load), one instance per process.
    static std::shared_ptr<const ColorNamesTable> Embedded();

    // rgb: CV_8UC3 in R,G,B order. Returns kNames CV_32F maps, each the cell average of the
    // per-pixel name probabilities, floor(rows/cell) x floor(cols/cell).
    std::vector<cv::Mat> Compute(const cv::Mat& rgb, int cell_px) const;

    const float* Row(int r, int g, int b) const {
        return &values_[static_cast<size_t>((r >> 3) + 32 * (g >> 3) + 1024 * (b >> 3)) * kNames];
    }

private:
    std::vector<float> values_;  // kRows * kNames
};

}  // namespace rgbdbench::otr
