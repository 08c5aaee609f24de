#include "analysis/report/plot/mark_extent.h"

#include <algorithm>
#include <cmath>

namespace eglider::plot {

void Extent::include(double value) {
  if (empty) {
    lo = hi = value;
    empty = false;
  } else {
    lo = std::min(lo, value);
    hi = std::max(hi, value);
  }
}

namespace {

struct ExtentOf {
  ScaleKind x_scale;
  ScaleKind y_scale;
  DataExtent* extent;

  bool placeable(ScaleKind kind, double value) const {
    return std::isfinite(value) && (kind == ScaleKind::kLinear || value > 0.0);
  }
  void include_x(double value) const {
    if (placeable(x_scale, value)) {
      extent->x.include(value);
    }
  }
  void include_y(double value) const {
    if (placeable(y_scale, value)) {
      extent->y.include(value);
    }
  }
  void include_points(const std::vector<double>& x, const std::vector<double>& y) const {
    for (std::size_t i = 0; i < std::min(x.size(), y.size()); ++i) {
      if (placeable(x_scale, x[i]) && placeable(y_scale, y[i])) {
        extent->x.include(x[i]);
        extent->y.include(y[i]);
      }
    }
  }
  void include_grid(const GridSamples& grid, double margin_in_spacings) const {
    if (grid.columns < 2 || grid.rows < 2) {
      return;  // the mark's own validation reports it
    }
    const double dx = (grid.x_last - grid.x_first) / (grid.columns - 1) * margin_in_spacings;
    const double dy = (grid.y_last - grid.y_first) / (grid.rows - 1) * margin_in_spacings;
    include_x(grid.x_first - dx);
    include_x(grid.x_last + dx);
    include_y(grid.y_first - dy);
    include_y(grid.y_last + dy);
  }
  void include_zero_y() const {
    if (y_scale == ScaleKind::kLinear) {
      extent->y.include(0.0);
    }
  }

  void operator()(const LineMark& m) const { include_points(m.x, m.y); }
  void operator()(const StepMark& m) const { include_points(m.x, m.y); }
  void operator()(const BandMark& m) const {
    include_points(m.x, m.lower);
    include_points(m.x, m.upper);
  }
  void operator()(const ScatterMark& m) const { include_points(m.x, m.y); }
  void operator()(const HistogramMark& m) const {
    for (const double edge : m.edges) {
      include_x(edge);
    }
    for (const double count : m.counts) {
      include_y(count);
    }
    include_zero_y();
  }
  void operator()(const BarMark& m) const {
    include_x(-0.5);
    include_x(static_cast<double>(m.categories.size()) - 0.5);
    double largest = 0.0;
    for (const double value : m.values) {
      include_y(value);
      largest = std::isfinite(value) ? std::max(largest, std::abs(value)) : largest;
    }
    include_zero_y();
    if (m.value_labels) {
      // Headroom for the value written above the tallest bar (and below the deepest one).
      for (const double value : m.values) {
        include_y(y_scale == ScaleKind::kLog ? value * 1.6
                                             : value + std::copysign(0.1 * largest, value));
      }
    }
  }
  void operator()(const CircleMark& m) const {
    include_points({m.cx - m.radius, m.cx + m.radius}, {m.cy - m.radius, m.cy + m.radius});
  }
  void operator()(const MarkerMark& m) const { include_points(m.x, m.y); }
  void operator()(const TextMark& m) const { include_points({m.x}, {m.y}); }
  void operator()(const HeatMapMark& m) const { include_grid(m.grid, 0.5); }
  void operator()(const CategoryMapMark& m) const { include_grid(m.grid, 0.5); }
  void operator()(const ContourMark& m) const { include_grid(m.grid, 0.0); }
};

}  // namespace

DataExtent data_extent(const Figure& figure) {
  DataExtent extent;
  for (const Mark& mark : figure.marks) {
    std::visit(ExtentOf{figure.x.scale, figure.y.scale, &extent}, mark);
  }
  return extent;
}

bool has_raster(const Figure& figure) {
  return std::any_of(figure.marks.begin(), figure.marks.end(), [](const Mark& mark) {
    return std::holds_alternative<HeatMapMark>(mark) ||
           std::holds_alternative<CategoryMapMark>(mark);
  });
}

const BarMark* categorical_bars(const Figure& figure) {
  for (const Mark& mark : figure.marks) {
    if (const auto* bars = std::get_if<BarMark>(&mark)) {
      return bars;
    }
  }
  return nullptr;
}

}  // namespace eglider::plot
