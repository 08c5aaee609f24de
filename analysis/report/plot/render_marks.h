#pragma once
// Each mark as SVG markup in the frame's pixel space, to be drawn inside the plot's clip path.
// std::invalid_argument for a malformed mark (lengths that differ, a map on a log axis, ...).
#include <string>
#include <vector>

#include "analysis/report/plot/marks.h"
#include "analysis/report/plot/plot_frame.h"
#include "analysis/report/plot/polyline_simplify.h"

namespace eglider::plot {

std::string render_mark(const Mark& mark, const PlotFrame& frame);

// render_lines.cpp
std::string render(const LineMark& mark, const PlotFrame& frame);
std::string render(const StepMark& mark, const PlotFrame& frame);
std::string render(const BandMark& mark, const PlotFrame& frame);
std::string render(const ContourMark& mark, const PlotFrame& frame);
// render_points.cpp
std::string render(const ScatterMark& mark, const PlotFrame& frame);
std::string render(const MarkerMark& mark, const PlotFrame& frame);
std::string render(const TextMark& mark, const PlotFrame& frame);
std::string render(const CircleMark& mark, const PlotFrame& frame);
// render_bars.cpp
std::string render(const HistogramMark& mark, const PlotFrame& frame);
std::string render(const BarMark& mark, const PlotFrame& frame);
// render_rasters.cpp
std::string render(const HeatMapMark& mark, const PlotFrame& frame);
std::string render(const CategoryMapMark& mark, const PlotFrame& frame);

// The data points in pixels, split into runs where a point cannot be placed on the scales (a
// NaN, or a value <= 0 on a log axis). `what` names the mark in the error for x and y of
// different lengths.
std::vector<std::vector<PixelPoint>> pixel_runs(const std::vector<double>& x,
                                                const std::vector<double>& y,
                                                const PlotFrame& frame, const char* what);

// The text element for a label: escaped, anchored, optionally haloed (white behind dark text,
// black behind light text).
std::string text_element(double x, double y, const std::string& text, TextAnchor anchor,
                         Color color, double size_px, bool halo);

}  // namespace eglider::plot
