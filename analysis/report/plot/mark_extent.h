#pragma once
// The data range the marks of a figure cover, from which its axes take their unset ends.
#include "analysis/report/plot/figure.h"

namespace eglider::plot {

struct Extent {
  double lo = 0.0;
  double hi = 0.0;
  bool empty = true;
  void include(double value);
};

struct DataExtent {
  Extent x;
  Extent y;
};

// Counts only values each axis's scale can place (finite, positive on a log scale), and only
// points whose both coordinates can be placed. Grid maps cover their cells, half a node spacing
// beyond the outer nodes; bars and histograms include zero on a linear y axis; a bar chart's x
// covers its categories at 0, 1, ..., n - 1 with half a slot either side, and its y leaves
// headroom for value labels.
DataExtent data_extent(const Figure& figure);

// Whether the figure draws a heat or category map (its axes then fit the data exactly).
bool has_raster(const Figure& figure);

// The bar chart that makes the x axis categorical, if any.
const BarMark* categorical_bars(const Figure& figure);

}  // namespace eglider::plot
