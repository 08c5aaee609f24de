#pragma once
// Keeping scatter plots of 10^5 Monte Carlo samples small. Two choices, for two questions:
// - thin_scatter draws a deterministic subset that never thins a rare category (the samples that
//   escaped or impacted are the ones a reader looks for), for "where did each outcome end up";
// - scatter_density bins all points into a grid for a heat map, for "where is the mass".
#include <cstddef>
#include <vector>

#include "analysis/report/plot/grid_samples.h"

namespace eglider::plot {

// Indices (ascending) of the points to draw out of point_count, at most max_points of them
// (max_points >= 1). category is empty (one category) or has one entry per point. The budget
// is filled from the smallest category up: each category keeps all of its points when they fit
// its even share of what remains, so every category with at most max_points / (number of
// categories) points is drawn in full; larger ones keep an evenly spaced subset in their order.
std::vector<std::size_t> thin_scatter(const std::vector<int>& category, std::size_t point_count,
                                      std::size_t max_points);

// Point counts on the nodes of a columns x rows grid spanning [x_first, x_last] x
// [y_first, y_last]: each point counts at its nearest node, points beyond half a cell outside
// the extent or with a non-finite coordinate are not counted, and nodes that no point reached
// are NaN so a heat map leaves them transparent.
GridSamples scatter_density(const std::vector<double>& x, const std::vector<double>& y,
                            double x_first, double x_last, double y_first, double y_last,
                            int columns, int rows);

}  // namespace eglider::plot
