#include "harness/report/PlotRenderer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace rgbdbench::harness {

namespace {

constexpr Color kBlack{0, 0, 0};
constexpr Color kAxisColor{60, 60, 60};
constexpr Color kGridColor{225, 225, 225};
constexpr Color kSubtitleColor{90, 90, 90};
constexpr Color kLegendBorder{190, 190, 190};
constexpr Color kWhite{255, 255, 255};

constexpr double kOuterPad = 14;
constexpr double kTickLength = 5;
constexpr double kLegendGap = 18;
constexpr double kLegendPad = 9;
constexpr double kLegendSample = 34;
constexpr double kLegendRowFactor = 1.55;  // row height / legend font size

// Tick label text with as many decimals as the step needs.
std::string TickLabel(double value, double step) {
    const int decimals = std::max(0, static_cast<int>(std::ceil(-std::log10(step) - 1e-9)));
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
    return buffer;
}

}  // namespace

Stroke CurveStroke(std::size_t index, double width_px) {
    static const Color kPalette[] = {
        {31, 119, 180},  {214, 39, 40},  {44, 160, 44}, {255, 127, 14},
        {148, 103, 189}, {23, 190, 207}, {140, 86, 75}, {227, 119, 194},
        {0, 0, 0},       {188, 189, 34}, {57, 59, 121}, {127, 127, 127},
    };
    constexpr std::size_t kColors = sizeof kPalette / sizeof kPalette[0];
    const double w = width_px;
    const std::vector<std::vector<double>> kDashes = {
        {}, {5 * w, 2.5 * w}, {1 * w, 1.8 * w}, {6 * w, 2 * w, 1 * w, 2 * w}};
    return Stroke{kPalette[index % kColors], width_px,
                  kDashes[(index + index / kColors) % kDashes.size()]};
}

std::vector<double> NiceTicks(double min, double max, int target_count) {
    if (!(max > min) || target_count < 1) {
        throw std::invalid_argument("NiceTicks: need min < max and target_count >= 1");
    }
    const double raw = (max - min) / target_count;
    const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
    double step = magnitude * 10;
    for (double factor : {1.0, 2.0, 5.0, 10.0}) {
        if (factor * magnitude >= raw * 0.999) {
            step = factor * magnitude;
            break;
        }
    }
    std::vector<double> ticks;
    for (double t = std::ceil(min / step - 1e-9) * step; t <= max + step * 1e-9; t += step) {
        ticks.push_back(std::abs(t) < step * 1e-9 ? 0.0 : t);
    }
    return ticks;
}

void RenderPlot(const Plot& plot, Canvas& canvas, const PlotStyle& style) {
    if (!(plot.x_max > plot.x_min) || !(plot.y_max > plot.y_min)) {
        throw std::invalid_argument("plot '" + plot.id + "': empty axis range");
    }
    const std::vector<double> x_ticks = NiceTicks(plot.x_min, plot.x_max, 10);
    const std::vector<double> y_ticks = NiceTicks(plot.y_min, plot.y_max, 10);
    const double x_step = x_ticks.size() > 1 ? x_ticks[1] - x_ticks[0] : 1;
    const double y_step = y_ticks.size() > 1 ? y_ticks[1] - y_ticks[0] : 1;

    // Layout: margins from the text they hold.
    double y_tick_width = 0;
    for (double t : y_ticks) {
        y_tick_width =
            std::max(y_tick_width, canvas.TextWidth(TickLabel(t, y_step), style.tick_size_px));
    }
    double legend_text_width = 0;
    for (const PlotCurve& curve : plot.curves) {
        legend_text_width =
            std::max(legend_text_width, canvas.TextWidth(curve.label, style.legend_size_px));
    }
    const double left = kOuterPad + style.label_size_px + 10 + y_tick_width + kTickLength + 4;
    const double top = kOuterPad + style.title_size_px + 6 +
                       (plot.subtitle.empty() ? 0 : style.subtitle_size_px + 4) + 12;
    const double bottom =
        kTickLength + 6 + style.tick_size_px + 12 + style.label_size_px + kOuterPad;
    const double pw = style.plot_width_px, ph = style.plot_height_px;
    const double row_height = style.legend_size_px * kLegendRowFactor;
    const double legend_x = left + pw + kLegendGap;
    const double legend_w = 2 * kLegendPad + kLegendSample + 8 + legend_text_width;
    const double legend_h = 2 * kLegendPad + row_height * static_cast<double>(plot.curves.size());
    const double title_width = std::max(canvas.TextWidth(plot.title, style.title_size_px),
                                        canvas.TextWidth(plot.subtitle, style.subtitle_size_px));
    const double width =
        std::max(legend_x + legend_w + kOuterPad, left + pw / 2 + title_width / 2 + kOuterPad);
    const double height = std::max(top + ph + bottom, top + legend_h + kOuterPad);
    canvas.Begin(std::ceil(width), std::ceil(height));

    auto to_canvas = [&](double x, double y) {
        const double cx = std::clamp((x - plot.x_min) / (plot.x_max - plot.x_min), 0.0, 1.0);
        const double cy = std::clamp((y - plot.y_min) / (plot.y_max - plot.y_min), 0.0, 1.0);
        return Point{left + cx * pw, top + ph - cy * ph};
    };

    // Grid, curves, frame, ticks.
    const Stroke grid{kGridColor, 1, {}};
    for (double t : x_ticks)
        canvas.DrawLine(to_canvas(t, plot.y_min), to_canvas(t, plot.y_max), grid);
    for (double t : y_ticks)
        canvas.DrawLine(to_canvas(plot.x_min, t), to_canvas(plot.x_max, t), grid);
    for (std::size_t i = 0; i < plot.curves.size(); ++i) {
        const PlotCurve& curve = plot.curves[i];
        if (curve.x.size() != curve.y.size()) {
            throw std::invalid_argument("plot '" + plot.id + "': curve '" + curve.label + "' has " +
                                        std::to_string(curve.x.size()) + " x and " +
                                        std::to_string(curve.y.size()) + " y values");
        }
        std::vector<Point> points;
        for (std::size_t k = 0; k < curve.x.size(); ++k) {
            points.push_back(to_canvas(curve.x[k], curve.y[k]));
        }
        canvas.DrawPolyline(points, CurveStroke(i, style.curve_width_px), curve.label);
    }
    const Stroke axis{kAxisColor, 1, {}};
    canvas.StrokeRect(Point{left, top}, pw, ph, axis);
    TextStyle tick_text{style.tick_size_px, kAxisColor, TextAnchor::kMiddle};
    for (double t : x_ticks) {
        const Point p = to_canvas(t, plot.y_min);
        canvas.DrawLine(p, Point{p.x, p.y + kTickLength}, axis);
        canvas.DrawText(TickLabel(t, x_step),
                        Point{p.x, p.y + kTickLength + 4 + style.tick_size_px * 0.8}, tick_text);
    }
    tick_text.anchor = TextAnchor::kEnd;
    for (double t : y_ticks) {
        const Point p = to_canvas(plot.x_min, t);
        canvas.DrawLine(Point{p.x - kTickLength, p.y}, p, axis);
        canvas.DrawText(TickLabel(t, y_step),
                        Point{p.x - kTickLength - 4, p.y + style.tick_size_px * 0.35}, tick_text);
    }

    // Labels and title.
    canvas.DrawText(plot.x_label,
                    Point{left + pw / 2, top + ph + kTickLength + 6 + style.tick_size_px + 12 +
                                             style.label_size_px * 0.8},
                    TextStyle{style.label_size_px, kBlack, TextAnchor::kMiddle});
    canvas.DrawText(plot.y_label, Point{kOuterPad + style.label_size_px * 0.8, top + ph / 2},
                    TextStyle{style.label_size_px, kBlack, TextAnchor::kMiddle, false, true});
    const double title_baseline = kOuterPad + style.title_size_px * 0.8;
    canvas.DrawText(plot.title, Point{left + pw / 2, title_baseline},
                    TextStyle{style.title_size_px, kBlack, TextAnchor::kMiddle, true});
    if (!plot.subtitle.empty()) {
        canvas.DrawText(plot.subtitle,
                        Point{left + pw / 2, title_baseline + 6 + style.subtitle_size_px},
                        TextStyle{style.subtitle_size_px, kSubtitleColor, TextAnchor::kMiddle});
    }

    // Legend, best first, beside the axes.
    if (plot.curves.empty()) return;
    canvas.FillRect(Point{legend_x, top}, legend_w, legend_h, kWhite);
    canvas.StrokeRect(Point{legend_x, top}, legend_w, legend_h, Stroke{kLegendBorder, 1, {}});
    for (std::size_t i = 0; i < plot.curves.size(); ++i) {
        const double row_middle = top + kLegendPad + row_height * (static_cast<double>(i) + 0.5);
        const double sample_x = legend_x + kLegendPad;
        canvas.DrawLine(Point{sample_x, row_middle}, Point{sample_x + kLegendSample, row_middle},
                        CurveStroke(i, style.curve_width_px));
        canvas.DrawText(
            plot.curves[i].label,
            Point{sample_x + kLegendSample + 8, row_middle + style.legend_size_px * 0.35},
            TextStyle{style.legend_size_px, kBlack, TextAnchor::kStart});
    }
}

}  // namespace rgbdbench::harness
