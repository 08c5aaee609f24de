#pragma once
// Values sampled on a regular grid of nodes, as the analyses write their maps: the first column
// at x_first, the last at x_last (likewise rows in y), row-major.
#include <cstddef>
#include <vector>

namespace eglider::plot {

struct GridSamples {
  double x_first = 0.0;
  double x_last = 1.0;
  double y_first = 0.0;
  double y_last = 1.0;
  int columns = 0;             // >= 2
  int rows = 0;                // >= 2
  std::vector<double> values;  // values[row * columns + column]; NaN where there is no value

  double at(int column, int row) const {
    return values[static_cast<std::size_t>(row) * static_cast<std::size_t>(columns) +
                  static_cast<std::size_t>(column)];
  }
};

// Node coordinates, exact at the first and last node.
double grid_x(const GridSamples& grid, double column);
double grid_y(const GridSamples& grid, double row);

// std::invalid_argument naming `what` unless there are at least 2 x 2 nodes, values has
// columns * rows entries and the extent is finite and non-empty.
void validate_grid(const GridSamples& grid, const char* what);

}  // namespace eglider::plot
