#pragma once
// What a figure draws: plain data, one struct per kind of mark, all coordinates in data units
// unless the name says _px. A mark with an empty label stays out of the legend.
#include <cstddef>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "analysis/report/plot/color.h"
#include "analysis/report/plot/grid_samples.h"

namespace eglider::plot {

enum class Dash { kSolid, kDashed, kDotted };

// A polyline; a non-finite y (or x) breaks it into pieces, for gaps in the data.
struct LineMark {
  std::vector<double> x;
  std::vector<double> y;
  Color color = okabe_ito(0);
  double width_px = 1.5;
  Dash dash = Dash::kSolid;
  std::string label;
};

// A step function as Kaplan-Meier curves are: y[i] holds from x[i] to x[i + 1], where it
// drops (or rises) to y[i + 1]. To carry the last value to the end of follow-up, repeat it at
// the last x.
struct StepMark {
  std::vector<double> x;
  std::vector<double> y;
  Color color = okabe_ito(0);
  double width_px = 1.5;
  Dash dash = Dash::kSolid;
  std::string label;
};

// The region between two curves sampled at the same x (a confidence band), drawn as straight
// segments or, with steps, as a step band that matches a StepMark.
struct BandMark {
  std::vector<double> x;
  std::vector<double> lower;
  std::vector<double> upper;
  bool steps = false;
  Color color = okabe_ito(0);
  double opacity = 0.25;
  std::string label;
};

// Small dots, coloured per point by category (index into category_colors; empty: all `color`).
// Above max_points the figure draws thin_scatter's subset (scatter_decimation.h), which keeps
// rare categories whole; larger categories are drawn first so rare ones end up on top.
struct ScatterMark {
  std::vector<double> x;
  std::vector<double> y;
  std::vector<int> category;
  std::vector<Color> category_colors = okabe_ito_palette();
  std::vector<std::string> category_labels;  // legend entries, one per category that has one
  Color color = okabe_ito(0);
  std::string label;  // the legend entry when there are no categories
  double radius_px = 2.0;
  double opacity = 0.8;
  std::size_t max_points = 5000;
};

// counts[i] points fell in [edges[i], edges[i + 1]).
struct HistogramMark {
  std::vector<double> edges;
  std::vector<double> counts;
  Color color = okabe_ito(0);
  double opacity = 0.85;
  std::string label;
};

// Bars over named categories. A figure with a BarMark has a categorical x axis: category i sits
// at x = i, so a TextMark at (i, value) annotates bar i.
struct BarMark {
  std::vector<std::string> categories;
  std::vector<double> values;
  std::vector<Color> colors;  // one per bar; empty: all `color`
  Color color = okabe_ito(0);
  bool value_labels = true;  // the value written above each bar
  std::string label;
};

// A circle of radius `radius` data units (an ellipse unless the axes are equal-aspect), such as
// the asteroid or the hold sphere.
struct CircleMark {
  double cx = 0.0;
  double cy = 0.0;
  double radius = 1.0;
  Color stroke = kBlack;
  double width_px = 1.2;
  Dash dash = Dash::kSolid;
  std::optional<Color> fill;  // none: unfilled
  double fill_opacity = 1.0;
  std::string label;
};

enum class MarkerShape { kCircle, kSquare, kTriangleUp, kTriangleDown, kDiamond, kCross, kPlus };

// The same marker at each point, e.g. one MarkerMark per class of equilibrium. Filled shapes
// get a thin black outline so they read on a heat map; kCross and kPlus are strokes.
struct MarkerMark {
  std::vector<double> x;
  std::vector<double> y;
  MarkerShape shape = MarkerShape::kCircle;
  Color color = okabe_ito(0);
  double size_px = 8.0;
  bool filled = true;
  std::string label;
};

enum class TextAnchor { kStart, kMiddle, kEnd };

struct TextMark {
  double x = 0.0;
  double y = 0.0;
  std::string text;
  TextAnchor anchor = TextAnchor::kStart;
  double dx_px = 0.0;  // offset from the point, y downwards
  double dy_px = 0.0;
  Color color = kBlack;
  double size_px = 11.0;
  bool halo = false;  // an outline behind the glyphs, for text over a heat map
};

// Continuous values on a grid, each node painted as the cell around it with viridis. NaN nodes
// are transparent, or nan_color. With band_levels (ascending) the values are binned into the
// bands between them, which draws filled contours. The figure's colour bar shows the first heat
// map. Needs linear axes.
struct HeatMapMark {
  GridSamples grid;
  std::optional<double> value_min;  // none: the smallest finite value
  std::optional<double> value_max;  // none: the largest finite value
  std::vector<double> band_levels;
  std::optional<Color> nan_color;
  std::string colorbar_label;
};

// Category indices on a grid (e.g. basin classes), each node painted as the cell around it with
// category_colors[index]; NaN or an index without a colour is transparent. Each category with a
// label gets a legend entry. Needs linear axes.
struct CategoryMapMark {
  GridSamples grid;
  std::vector<std::string> category_labels;
  std::vector<Color> category_colors = okabe_ito_palette();
};

// Contour lines of the grid at each level (marching_squares.h), optionally labelled with the
// level's value.
struct ContourMark {
  GridSamples grid;
  std::vector<double> levels;
  Color color = kBlack;
  double width_px = 1.0;
  Dash dash = Dash::kSolid;
  bool label_levels = false;
  std::string label;
};

using Mark =
    std::variant<LineMark, StepMark, BandMark, ScatterMark, HistogramMark, BarMark, CircleMark,
                 MarkerMark, TextMark, HeatMapMark, CategoryMapMark, ContourMark>;

}  // namespace eglider::plot
