// A Canvas drawn with OpenCV (anti-aliased lines, Hershey text), encoded as PNG. Drawn at
// `scale` device pixels per logical pixel (2 by default) so that thin lines and small text stay
// readable. Text is ASCII: other characters are drawn as '?'.
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "harness/report/Canvas.h"

namespace rgbdbench::harness {

class PngCanvas : public Canvas {
public:
    explicit PngCanvas(double scale = 2.0);

    double TextWidth(const std::string& text, double size_px) const override;
    void Begin(double width_px, double height_px) override;
    void FillRect(Point top_left, double width_px, double height_px, Color color) override;
    void StrokeRect(Point top_left, double width_px, double height_px,
                    const Stroke& stroke) override;
    void DrawLine(Point from, Point to, const Stroke& stroke) override;
    void DrawPolyline(const std::vector<Point>& points, const Stroke& stroke,
                      const std::string& name) override;
    void DrawText(const std::string& text, Point at, const TextStyle& style) override;

    // The drawing (8-bit BGR), ceil(width * scale) x ceil(height * scale) device pixels.
    const cv::Mat& Image() const { return image_; }
    // The drawing as a PNG file's bytes. Throws std::runtime_error if encoding fails.
    std::vector<std::uint8_t> EncodePng() const;

private:
    cv::Point Device(Point p) const;  // in 1/8 device pixels (OpenCV shift 3)
    double FontScale(double size_px) const;
    int TextThickness(const TextStyle& style) const;

    double scale_;
    cv::Mat image_;
};

}  // namespace rgbdbench::harness
