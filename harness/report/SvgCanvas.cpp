#include "harness/report/SvgCanvas.h"
#include "harness/report/MarkupEscape.h"

#include <cstdio>

namespace rgbdbench::harness {

namespace {

constexpr const char* kFontFamily = "DejaVu Sans, Helvetica, Arial, sans-serif";

std::string Number(double value) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.2f", value);
    std::string text = buffer;
    text.erase(text.find_last_not_of('0') + 1);
    if (text.back() == '.') text.pop_back();
    return text == "-0" ? "0" : text;
}

std::string Hex(Color color) {
    char buffer[8];
    std::snprintf(buffer, sizeof buffer, "#%02x%02x%02x", color.r, color.g, color.b);
    return buffer;
}

std::string StrokeAttributes(const Stroke& stroke) {
    std::string attributes = " fill=\"none\" stroke=\"" + Hex(stroke.color) + "\" stroke-width=\"" +
                             Number(stroke.width_px) + "\"";
    if (!stroke.dash_px.empty()) {
        attributes += " stroke-dasharray=\"";
        for (size_t i = 0; i < stroke.dash_px.size(); ++i) {
            attributes += (i ? " " : "") + Number(stroke.dash_px[i]);
        }
        attributes += "\"";
    }
    return attributes;
}

}  // namespace

double SvgCanvas::TextWidth(const std::string& text, double size_px) const {
    // Advance widths of DejaVu Sans (the widest of the listed fonts), in em, by character class.
    double em = 0;
    for (unsigned char c : text) {
        if ((c & 0xC0) == 0x80) continue;  // UTF-8 continuation byte
        if (std::string("il.,:;|!'[]()").find(static_cast<char>(c)) != std::string::npos) {
            em += 0.36;
        } else if (c == ' ') {
            em += 0.32;
        } else if ((c >= 'A' && c <= 'Z') || c == 'm' || c == 'w' || c == '@') {
            em += 0.78;
        } else {
            em += 0.64;
        }
    }
    return em * size_px;
}

void SvgCanvas::Begin(double width_px, double height_px) {
    width_px_ = width_px;
    height_px_ = height_px;
    body_.clear();
    FillRect(Point{0, 0}, width_px, height_px, Color{255, 255, 255});
}

void SvgCanvas::FillRect(Point top_left, double width_px, double height_px, Color color) {
    body_ += "<rect x=\"" + Number(top_left.x) + "\" y=\"" + Number(top_left.y) + "\" width=\"" +
             Number(width_px) + "\" height=\"" + Number(height_px) + "\" fill=\"" + Hex(color) +
             "\"/>\n";
}

void SvgCanvas::StrokeRect(Point top_left, double width_px, double height_px,
                           const Stroke& stroke) {
    body_ += "<rect x=\"" + Number(top_left.x) + "\" y=\"" + Number(top_left.y) + "\" width=\"" +
             Number(width_px) + "\" height=\"" + Number(height_px) + "\"" +
             StrokeAttributes(stroke) + "/>\n";
}

void SvgCanvas::DrawLine(Point from, Point to, const Stroke& stroke) {
    body_ += "<line x1=\"" + Number(from.x) + "\" y1=\"" + Number(from.y) + "\" x2=\"" +
             Number(to.x) + "\" y2=\"" + Number(to.y) + "\"" + StrokeAttributes(stroke) + "/>\n";
}

void SvgCanvas::DrawPolyline(const std::vector<Point>& points, const Stroke& stroke,
                             const std::string& name) {
    std::string coordinates;
    for (const Point& p : points) {
        coordinates += (coordinates.empty() ? "" : " ") + Number(p.x) + "," + Number(p.y);
    }
    body_ += "<polyline points=\"" + coordinates + "\"" + StrokeAttributes(stroke) +
             " stroke-linejoin=\"round\"><title>" + EscapeMarkup(name) + "</title></polyline>\n";
}

void SvgCanvas::DrawText(const std::string& text, Point at, const TextStyle& style) {
    static const char* kAnchors[] = {"start", "middle", "end"};
    std::string element = "<text x=\"" + Number(at.x) + "\" y=\"" + Number(at.y) +
                          "\" font-size=\"" + Number(style.size_px) + "\" fill=\"" +
                          Hex(style.color) + "\" text-anchor=\"" +
                          kAnchors[static_cast<int>(style.anchor)] + "\"";
    if (style.bold) element += " font-weight=\"bold\"";
    if (style.vertical) {
        element += " transform=\"rotate(-90 " + Number(at.x) + " " + Number(at.y) + ")\"";
    }
    body_ += element + ">" + EscapeMarkup(text) + "</text>\n";
}

std::string SvgCanvas::Element() const {
    return "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + Number(width_px_) +
           "\" height=\"" + Number(height_px_) + "\" viewBox=\"0 0 " + Number(width_px_) + " " +
           Number(height_px_) + "\" font-family=\"" + kFontFamily + "\">\n" + body_ + "</svg>\n";
}

std::string SvgCanvas::Document() const {
    return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n" + Element();
}

}  // namespace rgbdbench::harness
