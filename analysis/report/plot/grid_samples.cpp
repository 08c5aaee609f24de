#include "analysis/report/plot/grid_samples.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace eglider::plot {
namespace {

double node(double first, double last, double index, int count) {
  const double t = index / (count - 1);
  return (1.0 - t) * first + t * last;
}

}  // namespace

double grid_x(const GridSamples& grid, double column) {
  return node(grid.x_first, grid.x_last, column, grid.columns);
}

double grid_y(const GridSamples& grid, double row) {
  return node(grid.y_first, grid.y_last, row, grid.rows);
}

void validate_grid(const GridSamples& grid, const char* what) {
  const std::string name = what;
  if (grid.columns < 2 || grid.rows < 2) {
    throw std::invalid_argument(name + ": the grid needs at least 2 x 2 nodes");
  }
  if (grid.values.size() !=
      static_cast<std::size_t>(grid.columns) * static_cast<std::size_t>(grid.rows)) {
    throw std::invalid_argument(name + ": the grid has " + std::to_string(grid.values.size()) +
                                " values for " + std::to_string(grid.columns) + " x " +
                                std::to_string(grid.rows) + " nodes");
  }
  const bool finite = std::isfinite(grid.x_first) && std::isfinite(grid.x_last) &&
                      std::isfinite(grid.y_first) && std::isfinite(grid.y_last);
  if (!finite || grid.x_first == grid.x_last || grid.y_first == grid.y_last) {
    throw std::invalid_argument(name + ": the grid's extent must be finite and non-empty");
  }
}

}  // namespace eglider::plot
