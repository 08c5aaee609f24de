#pragma once
// Fewer vertices for long lines (a Kaplan-Meier curve of 10^5 samples, a contour on a 2048^2 map)
// at no visible cost: Ramer-Douglas-Peucker in pixel space with a sub-pixel tolerance.
#include <vector>

namespace eglider::plot {

struct PixelPoint {
  double x = 0.0;
  double y = 0.0;
};

// The subset of `points` (first and last always kept, order preserved) whose polyline stays
// within `tolerance_px` of every dropped point.
std::vector<PixelPoint> simplify_polyline(const std::vector<PixelPoint>& points,
                                          double tolerance_px);

// A quarter of a pixel: below what a screen or a 300-dpi print of the figure can show.
constexpr double kSimplifyTolerancePx = 0.25;

}  // namespace eglider::plot
