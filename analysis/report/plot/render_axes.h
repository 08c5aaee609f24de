#pragma once
// The frame around the plot area: grid lines behind the marks, then axes, ticks and labels.
#include <string>

#include "analysis/report/plot/figure.h"
#include "analysis/report/plot/plot_frame.h"

namespace eglider::plot {

// Light lines at the major ticks (no vertical ones over categories); nothing when disabled.
std::string render_grid_lines(const Figure& figure, const PlotFrame& frame);

// The plot area's outline, outward tick marks with their labels, and the axis labels.
std::string render_axes(const Figure& figure, const PlotFrame& frame);

}  // namespace eglider::plot
