// The pinhole camera of one image of the pre-image's pyramid: u = fx x / z + cx, v = fy y / z + cy
// (pixel centres at integer coordinates, x right, y down, z forward). A crop or a pyramid level
// is just another camera, so every map of the pre-image is a small self-contained image.
#pragma once

#include <Eigen/Core>

namespace rgbdbench::preimage {

struct PinholeCamera {
    float fx = 1, fy = 1, cx = 0, cy = 0;

    Eigen::Vector2f Project(const Eigen::Vector3f& p) const {
        return {fx * p.x() / p.z() + cx, fy * p.y() / p.z() + cy};
    }
    Eigen::Vector3f BackProject(float u, float v, float z) const {
        return {(u - cx) * z / fx, (v - cy) * z / fy, z};
    }
    // The same camera for the image cropped at (x0, y0).
    PinholeCamera Cropped(int x0, int y0) const { return {fx, fy, cx - x0, cy - y0}; }
    // The camera of the image downsampled by 2 (pixel (i, j) covers pixels 2i..2i+1).
    PinholeCamera Halved() const {
        return {fx / 2, fy / 2, (cx + 0.5f) / 2 - 0.5f, (cy + 0.5f) / 2 - 0.5f};
    }
};

// The pixel whose centre is nearest to coordinate c: floor(c + 0.5) without a libm call (the
// per-point loops of ICP and rendering spent 6% of their time in lround).
inline int NearestPixel(float c) {
    const float s = c + 0.5f;
    const int i = static_cast<int>(s);
    return i - (s < static_cast<float>(i) ? 1 : 0);
}

}  // namespace rgbdbench::preimage
