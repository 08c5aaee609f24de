#pragma once
// One plot: axes, marks, legend. render_svg (render_figure.h) turns it into SVG markup.
#include <optional>
#include <string>
#include <vector>

#include "analysis/report/plot/marks.h"
#include "analysis/report/plot/scale.h"

namespace eglider::plot {

struct AxisSettings {
  std::string label;  // with units: "x [m]"
  ScaleKind scale = ScaleKind::kLinear;
  // Unset ends come from the marks' data: widened to nice ticks, or to whole decades on a log
  // scale, except that a figure with a heat or category map fits the data exactly (padding
  // around a raster reads as missing data).
  std::optional<double> min;
  std::optional<double> max;
  int target_ticks = 6;
};

enum class LegendPosition { kNone, kTopRight, kTopLeft, kBottomRight, kBottomLeft, kOutsideRight };

struct Figure {
  std::string title;        // drawn above the plot and written as the SVG's <title>
  std::string description;  // optional <desc> for screen readers
  double width_px = 640.0;
  double height_px = 400.0;
  AxisSettings x;
  AxisSettings y;
  // Equal data units per pixel on both axes (drawing bodies and regions to scale): the axis with
  // fewer units per pixel is widened about its centre. Linear axes only.
  bool equal_aspect = false;
  bool grid_lines = true;
  LegendPosition legend = LegendPosition::kTopRight;
  std::vector<Mark> marks;
};

}  // namespace eglider::plot
