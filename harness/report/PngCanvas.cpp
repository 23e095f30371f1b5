#include "harness/report/PngCanvas.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace rgbdbench::harness {

namespace {

constexpr int kShift = 3;  // OpenCV fixed-point bits for sub-pixel drawing
constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
// Hershey simplex: getTextSize height at scale 1 is ~22 px for a cap height; a font of size S
// has a cap height of about 0.72 S.
constexpr double kCapHeightPerEm = 0.72;
constexpr double kHersheyCapHeight = 22.0;

cv::Scalar Bgr(Color color) { return cv::Scalar(color.b, color.g, color.r); }

std::string Ascii(const std::string& text) {
    std::string ascii;
    for (size_t i = 0; i < text.size(); ++i) {
        const auto c = static_cast<unsigned char>(text[i]);
        if (c < 0x80) {
            ascii += static_cast<char>(c);
        } else if ((c & 0xC0) == 0xC0) {
            ascii += '?';  // one '?' per code point
        }
    }
    return ascii;
}

// The pieces of `points` that are "on" under the dash pattern.
std::vector<std::vector<Point>> DashPieces(const std::vector<Point>& points,
                                           const std::vector<double>& dash) {
    if (dash.empty() || points.size() < 2) return {points};
    std::vector<std::vector<Point>> pieces;
    size_t phase = 0;
    double left_in_phase = dash[0];
    std::vector<Point> current = {points[0]};
    for (size_t k = 1; k < points.size(); ++k) {
        Point from = points[k - 1];
        const Point to = points[k];
        double length = std::hypot(to.x - from.x, to.y - from.y);
        while (length > 0) {
            const double step = std::min(length, left_in_phase);
            const double t = step / length;
            const Point mid{from.x + (to.x - from.x) * t, from.y + (to.y - from.y) * t};
            if (phase % 2 == 0) current.push_back(mid);
            from = mid;
            length -= step;
            left_in_phase -= step;
            if (left_in_phase <= 1e-9) {
                if (phase % 2 == 0 && current.size() > 1) pieces.push_back(current);
                current.clear();
                phase = (phase + 1) % dash.size();
                left_in_phase = dash[phase];
                if (phase % 2 == 0) current.push_back(from);
            }
        }
    }
    if (phase % 2 == 0 && current.size() > 1) pieces.push_back(current);
    return pieces;
}

}  // namespace

PngCanvas::PngCanvas(double scale) : scale_(scale) {
    if (!(scale > 0)) throw std::invalid_argument("PngCanvas: scale must be > 0");
}

double PngCanvas::FontScale(double size_px) const {
    return size_px * scale_ * kCapHeightPerEm / kHersheyCapHeight;
}

int PngCanvas::TextThickness(const TextStyle& style) const {
    const int thickness = std::max(1, static_cast<int>(std::lround(style.size_px * scale_ / 20)));
    return style.bold ? thickness + 1 : thickness;
}

double PngCanvas::TextWidth(const std::string& text, double size_px) const {
    int baseline = 0;
    const TextStyle bold{size_px, {}, TextAnchor::kStart, true};
    const cv::Size size =
        cv::getTextSize(Ascii(text), kFont, FontScale(size_px), TextThickness(bold), &baseline);
    return size.width / scale_;
}

cv::Point PngCanvas::Device(Point p) const {
    return cv::Point(static_cast<int>(std::lround(p.x * scale_ * (1 << kShift))),
                     static_cast<int>(std::lround(p.y * scale_ * (1 << kShift))));
}

void PngCanvas::Begin(double width_px, double height_px) {
    image_ =
        cv::Mat(static_cast<int>(std::ceil(height_px * scale_)),
                static_cast<int>(std::ceil(width_px * scale_)), CV_8UC3, cv::Scalar(255, 255, 255));
}

void PngCanvas::FillRect(Point top_left, double width_px, double height_px, Color color) {
    cv::rectangle(image_, Device(top_left),
                  Device(Point{top_left.x + width_px, top_left.y + height_px}), Bgr(color),
                  cv::FILLED, cv::LINE_AA, kShift);
}

void PngCanvas::StrokeRect(Point top_left, double width_px, double height_px,
                           const Stroke& stroke) {
    const Point tl = top_left, br{top_left.x + width_px, top_left.y + height_px};
    DrawPolyline({tl, Point{br.x, tl.y}, br, Point{tl.x, br.y}, tl}, stroke, "");
}

void PngCanvas::DrawLine(Point from, Point to, const Stroke& stroke) {
    DrawPolyline({from, to}, stroke, "");
}

void PngCanvas::DrawPolyline(const std::vector<Point>& points, const Stroke& stroke,
                             const std::string& /*name*/) {
    const int thickness = std::max(1, static_cast<int>(std::lround(stroke.width_px * scale_)));
    for (const std::vector<Point>& piece : DashPieces(points, stroke.dash_px)) {
        std::vector<cv::Point> device;
        for (const Point& p : piece) device.push_back(Device(p));
        cv::polylines(image_, device, false, Bgr(stroke.color), thickness, cv::LINE_AA, kShift);
    }
}

void PngCanvas::DrawText(const std::string& text, Point at, const TextStyle& style) {
    const std::string ascii = Ascii(text);
    const double font_scale = FontScale(style.size_px);
    const int thickness = TextThickness(style);
    int baseline = 0;
    const cv::Size size = cv::getTextSize(ascii, kFont, font_scale, thickness, &baseline);
    const double shift = style.anchor == TextAnchor::kStart    ? 0
                         : style.anchor == TextAnchor::kMiddle ? size.width / 2.0
                                                               : size.width;
    const int ax = static_cast<int>(std::lround(at.x * scale_));
    const int ay = static_cast<int>(std::lround(at.y * scale_));
    if (!style.vertical) {
        cv::putText(image_, ascii, cv::Point(ax - static_cast<int>(shift), ay), kFont, font_scale,
                    Bgr(style.color), thickness, cv::LINE_AA);
        return;
    }
    // Vertical text: draw horizontally into a coverage mask, turn it, blend it in.
    const int pad = thickness + 2;
    cv::Mat mask(size.height + baseline + 2 * pad, size.width + 2 * pad, CV_8UC1, cv::Scalar(0));
    cv::putText(mask, ascii, cv::Point(pad, pad + size.height), kFont, font_scale, cv::Scalar(255),
                thickness, cv::LINE_AA);
    cv::rotate(mask, mask, cv::ROTATE_90_COUNTERCLOCKWISE);
    // In the turned mask the baseline is the column at pad + size.height from the left and the
    // text starts at the bottom; put the anchor there.
    const int left = ax - (pad + size.height);
    const int top = ay + static_cast<int>(shift) - (mask.rows - pad);
    const cv::Rect target =
        cv::Rect(left, top, mask.cols, mask.rows) & cv::Rect(0, 0, image_.cols, image_.rows);
    const cv::Vec3b color(style.color.b, style.color.g, style.color.r);
    for (int y = target.y; y < target.y + target.height; ++y) {
        for (int x = target.x; x < target.x + target.width; ++x) {
            const double alpha = mask.at<std::uint8_t>(y - top, x - left) / 255.0;
            cv::Vec3b& pixel = image_.at<cv::Vec3b>(y, x);
            for (int ch = 0; ch < 3; ++ch) {
                pixel[ch] =
                    cv::saturate_cast<std::uint8_t>(pixel[ch] * (1 - alpha) + color[ch] * alpha);
            }
        }
    }
}

std::vector<std::uint8_t> PngCanvas::EncodePng() const {
    std::vector<std::uint8_t> bytes;
    if (image_.empty() || !cv::imencode(".png", image_, bytes)) {
        throw std::runtime_error("PngCanvas: could not encode the drawing as PNG");
    }
    return bytes;
}

}  // namespace rgbdbench::harness
