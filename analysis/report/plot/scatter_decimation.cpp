#include "analysis/report/plot/scatter_decimation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>

namespace eglider::plot {

std::vector<std::size_t> thin_scatter(const std::vector<int>& category, std::size_t point_count,
                                      std::size_t max_points) {
  if (max_points == 0) {
    throw std::invalid_argument("thin scatter: max_points must be at least 1");
  }
  if (!category.empty() && category.size() != point_count) {
    throw std::invalid_argument("thin scatter: need one category per point");
  }
  const auto category_of = [&](std::size_t i) { return category.empty() ? 0 : category[i]; };
  std::map<int, std::vector<std::size_t>> members;
  for (std::size_t i = 0; i < point_count; ++i) {
    members[category_of(i)].push_back(i);
  }
  std::vector<const std::vector<std::size_t>*> by_size;
  for (const auto& [name, indices] : members) {
    by_size.push_back(&indices);
  }
  std::stable_sort(by_size.begin(), by_size.end(),
                   [](const auto* a, const auto* b) { return a->size() < b->size(); });

  std::vector<std::size_t> kept;
  std::size_t budget = std::min(max_points, point_count);
  for (std::size_t k = 0; k < by_size.size(); ++k) {
    const std::vector<std::size_t>& indices = *by_size[k];
    const std::size_t share = budget / (by_size.size() - k);
    const std::size_t keep = std::min(indices.size(), share);
    for (std::size_t j = 0; j < keep; ++j) {
      kept.push_back(indices[j * indices.size() / keep]);
    }
    budget -= keep;
  }
  std::sort(kept.begin(), kept.end());
  return kept;
}

GridSamples scatter_density(const std::vector<double>& x, const std::vector<double>& y,
                            double x_first, double x_last, double y_first, double y_last,
                            int columns, int rows) {
  if (x.size() != y.size()) {
    throw std::invalid_argument("scatter density: x and y differ in length");
  }
  GridSamples grid{x_first, x_last, y_first, y_last, columns, rows, {}};
  grid.values.assign(
      static_cast<std::size_t>(std::max(columns, 0)) * static_cast<std::size_t>(std::max(rows, 0)),
      0.0);
  validate_grid(grid, "scatter density");
  const auto nearest = [](double value, double first, double last, int count) {
    return std::round((value - first) / (last - first) * (count - 1));
  };
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double column = nearest(x[i], x_first, x_last, columns);
    const double row = nearest(y[i], y_first, y_last, rows);
    if (std::isfinite(column) && std::isfinite(row) && column >= 0 && column < columns &&
        row >= 0 && row < rows) {
      grid.values[static_cast<std::size_t>(row) * static_cast<std::size_t>(columns) +
                  static_cast<std::size_t>(column)] += 1.0;
    }
  }
  for (double& count : grid.values) {
    if (count == 0.0) {
      count = std::numeric_limits<double>::quiet_NaN();
    }
  }
  return grid;
}

}  // namespace eglider::plot
