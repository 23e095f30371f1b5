#include "ModelBoxShape.h"

#include <algorithm>
#include <stdexcept>

namespace rgbdbench::otr {

ModelBoxShape::ModelBoxShape(double max_change) : max_change_(max_change) {
    if (!(max_change >= 1)) throw std::invalid_argument("ModelBoxShape: max_change must be >= 1");
}

void ModelBoxShape::Reset() {
    has_reference_ = false;
    width_factor_ = height_factor_ = 1;
}

void ModelBoxShape::Observe(double width, double height, double filter_scale) {
    if (!(width > 0 && height > 0 && filter_scale > 0)) return;
    if (!has_reference_) {
        has_reference_ = true;
        ref_width_ = width;
        ref_height_ = height;
        ref_scale_ = filter_scale;
        ref_width_factor_ = width_factor_;
        ref_height_factor_ = height_factor_;
        return;
    }
    const double scale_change = filter_scale / ref_scale_;
    const auto clamp = [this](double f) { return std::clamp(f, 1 / max_change_, max_change_); };
    width_factor_ = clamp(ref_width_factor_ * width / ref_width_ / scale_change);
    height_factor_ = clamp(ref_height_factor_ * height / ref_height_ / scale_change);
}

}  // namespace rgbdbench::otr
