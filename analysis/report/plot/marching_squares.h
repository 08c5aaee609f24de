#pragma once
// Contour lines of gridded values by marching squares.
//
// A node counts as above the level when value >= level. Each cell whose four corners are all
// finite contributes the segments joining the points where the level crosses its edges, found by
// linear interpolation along the edge; a cell with a NaN corner contributes nothing, so contours
// stop at the edge of missing data. The two saddle cells (diagonally opposite corners above)
// are resolved by the mean of the four corners, the bilinear interpolant's value at the centre:
// when the centre is above the level the above corners are joined through it and the segments cut
// off the two below corners; otherwise they cut off the two above corners.
//
// Accuracy: a crossing point is exact for a function linear along the edge. For a smooth f it
// errs by the interpolation error along the edge; for f = x^2 + y^2 at level r^2 the point falls
// inside the circle by at most h^2 / (4 r) for an edge of length h (|f - L| <= h^2 / 4 there).
#include <vector>

#include "analysis/report/plot/grid_samples.h"

namespace eglider::plot {

struct ContourPoint {
  double x = 0.0;
  double y = 0.0;
};

struct ContourSegment {
  ContourPoint a;
  ContourPoint b;
};

// A chain of joined segments. Closed: the last point is the first one again.
struct ContourLine {
  std::vector<ContourPoint> points;
  bool closed = false;
};

// The segments of each cell, in cell order (row by row).
std::vector<ContourSegment> contour_segments(const GridSamples& grid, double level);

// The same segments joined end to end through the cell edges they share: loops come back closed,
// and a line that reaches the grid's border or missing data stays open.
std::vector<ContourLine> contour_lines(const GridSamples& grid, double level);

}  // namespace eglider::plot
