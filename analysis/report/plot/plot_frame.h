#pragma once
// Where everything goes: the plot area within the figure, each axis's scale (domain and pixels)
// and ticks, and the room to the right for a colour bar and an outside legend.
#include <string>
#include <vector>

#include "analysis/report/plot/figure.h"

namespace eglider::plot {

struct AxisTicks {
  std::vector<double> major;
  std::vector<std::string> labels;  // one per major tick
  std::vector<double> minor;        // unlabelled (log axes)
};

struct PlotFrame {
  double left = 0.0;  // plot area, in pixels from the figure's top-left corner
  double top = 0.0;
  double width = 0.0;
  double height = 0.0;
  Scale x;  // domain_lo at the left edge
  Scale y;  // domain_lo at the bottom edge
  AxisTicks x_ticks;
  AxisTicks y_ticks;
  bool categorical_x = false;     // ticks at the bar chart's categories, no vertical grid lines
  double right_panel_left = 0.0;  // where the colour bar, then an outside legend, begin
};

// std::invalid_argument for settings that cannot be drawn: a log axis with a non-positive end,
// equal aspect on a log axis, min not below max, a figure too small for its margins.
PlotFrame plot_frame(const Figure& figure);

}  // namespace eglider::plot
