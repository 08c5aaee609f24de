#pragma once
// The legend: one entry per labelled mark (per labelled category for scatter and category maps),
// in the order the marks were added.
#include <string>
#include <vector>

#include "analysis/report/plot/figure.h"

namespace eglider::plot {

enum class Swatch { kLine, kArea, kMarker, kDot };

struct LegendEntry {
  std::string label;
  Swatch swatch = Swatch::kLine;
  Color color;
  Dash dash = Dash::kSolid;
  double width_px = 1.5;
  MarkerShape shape = MarkerShape::kCircle;
  bool filled = true;
  double opacity = 1.0;
};

std::vector<LegendEntry> legend_entries(const Figure& figure);

struct LegendSize {
  double width_px = 0.0;
  double height_px = 0.0;
};
LegendSize legend_size(const std::vector<LegendEntry>& entries);

// A framed box with its top-left corner at (left, top).
std::string render_legend(const std::vector<LegendEntry>& entries, double left, double top);

}  // namespace eglider::plot
