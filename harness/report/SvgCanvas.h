// A Canvas that writes a standalone SVG document (hand-written XML, no dependencies).
#pragma once

#include <string>

#include "harness/report/Canvas.h"

namespace rgbdbench::harness {

class SvgCanvas : public Canvas {
public:
    double TextWidth(const std::string& text, double size_px) const override;
    void Begin(double width_px, double height_px) override;
    void FillRect(Point top_left, double width_px, double height_px, Color color) override;
    void StrokeRect(Point top_left, double width_px, double height_px,
                    const Stroke& stroke) override;
    void DrawLine(Point from, Point to, const Stroke& stroke) override;
    void DrawPolyline(const std::vector<Point>& points, const Stroke& stroke,
                      const std::string& name) override;
    void DrawText(const std::string& text, Point at, const TextStyle& style) override;

    // The complete document (XML declaration, <svg> root), ready to write as a .svg file.
    std::string Document() const;
    // The <svg> element alone, for inlining in HTML.
    std::string Element() const;

private:
    double width_px_ = 0, height_px_ = 0;
    std::string body_;
};

}  // namespace rgbdbench::harness
