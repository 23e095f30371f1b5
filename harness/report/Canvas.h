// The drawing surface a plot is rendered on; SvgCanvas and PngCanvas implement it, so both
// files of a plot come from the same layout (PlotRenderer).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace rgbdbench::harness {

struct Color {
    std::uint8_t r = 0, g = 0, b = 0;
};

// Canvas coordinates in logical pixels: origin top-left, y down.
struct Point {
    double x = 0, y = 0;
};

struct Stroke {
    Color color;
    double width_px = 1;
    std::vector<double> dash_px;  // on, off, on, off ... lengths; empty = solid
};

enum class TextAnchor { kStart, kMiddle, kEnd };

struct TextStyle {
    double size_px = 12;  // font size (em height)
    Color color;
    TextAnchor anchor = TextAnchor::kStart;
    bool bold = false;
    bool vertical = false;  // rotated 90 degrees counter-clockwise (reads bottom to top)
};

class Canvas {
public:
    virtual ~Canvas() = default;
    // Width of `text` at `size_px`, for layout; never less than the drawn width.
    virtual double TextWidth(const std::string& text, double size_px) const = 0;
    // Starts a drawing of the given size on a white background, discarding any earlier one.
    virtual void Begin(double width_px, double height_px) = 0;
    virtual void FillRect(Point top_left, double width_px, double height_px, Color color) = 0;
    virtual void StrokeRect(Point top_left, double width_px, double height_px,
                            const Stroke& stroke) = 0;
    // Axes, ticks, grid and legend samples.
    virtual void DrawLine(Point from, Point to, const Stroke& stroke) = 0;
    // A data curve, named for viewers that can show it (SVG <title>).
    virtual void DrawPolyline(const std::vector<Point>& points, const Stroke& stroke,
                              const std::string& name) = 0;
    // `at` is the anchor point on the text's baseline (for vertical text, the baseline runs
    // upwards through `at`).
    virtual void DrawText(const std::string& text, Point at, const TextStyle& style) = 0;
};

}  // namespace rgbdbench::harness
