// Lays out and draws a Plot on a Canvas: axes with ticks and grid, axis labels, title, and the
// legend to the right of the axes (so it never hides a curve, however many there are).
#pragma once

#include <cstddef>
#include <vector>

#include "harness/report/Canvas.h"
#include "harness/report/Plot.h"

namespace rgbdbench::harness {

struct PlotStyle {
    double plot_width_px = 480;  // the axes' box; the canvas grows around it
    double plot_height_px = 360;
    double title_size_px = 17;
    double subtitle_size_px = 12;
    double label_size_px = 14;
    double tick_size_px = 12;
    double legend_size_px = 13;
    double curve_width_px = 2;
};

// Starts the canvas at the size the layout needs and draws the plot. Curve i is drawn with
// CurveStroke(i).
void RenderPlot(const Plot& plot, Canvas& canvas, const PlotStyle& style = {});

// Colour and dash pattern of the i-th curve: 12 distinct colours, each combined with one of 4
// dash patterns (solid, dashed, dotted, dash-dot), so the first 12 curves all differ in both.
Stroke CurveStroke(std::size_t index, double width_px);

// Tick positions at a "nice" step (1, 2 or 5 times a power of ten) covering [min, max] with
// about target_count intervals.
std::vector<double> NiceTicks(double min, double max, int target_count);

}  // namespace rgbdbench::harness
