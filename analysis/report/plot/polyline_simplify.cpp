#include "analysis/report/plot/polyline_simplify.h"

#include <cmath>
#include <cstddef>
#include <utility>

namespace eglider::plot {
namespace {

// Distance from p to the segment a-b (to a itself when the segment has no length, as for a
// closed loop's ends).
double distance_to_segment(PixelPoint p, PixelPoint a, PixelPoint b) {
  const double dx = b.x - a.x;
  const double dy = b.y - a.y;
  const double length2 = dx * dx + dy * dy;
  double t = 0.0;
  if (length2 > 0.0) {
    t = ((p.x - a.x) * dx + (p.y - a.y) * dy) / length2;
    t = t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
  }
  return std::hypot(p.x - (a.x + t * dx), p.y - (a.y + t * dy));
}

}  // namespace

std::vector<PixelPoint> simplify_polyline(const std::vector<PixelPoint>& points,
                                          double tolerance_px) {
  if (points.size() < 3) {
    return points;
  }
  std::vector<bool> keep(points.size(), false);
  keep.front() = true;
  keep.back() = true;
  // An explicit stack: a recursion over 10^5 vertices could overflow the call stack.
  std::vector<std::pair<std::size_t, std::size_t>> spans = {{0, points.size() - 1}};
  while (!spans.empty()) {
    const auto [first, last] = spans.back();
    spans.pop_back();
    double farthest = -1.0;
    std::size_t farthest_index = first;
    for (std::size_t i = first + 1; i < last; ++i) {
      const double distance = distance_to_segment(points[i], points[first], points[last]);
      if (distance > farthest) {
        farthest = distance;
        farthest_index = i;
      }
    }
    if (farthest > tolerance_px) {
      keep[farthest_index] = true;
      spans.push_back({first, farthest_index});
      spans.push_back({farthest_index, last});
    }
  }
  std::vector<PixelPoint> kept;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (keep[i]) {
      kept.push_back(points[i]);
    }
  }
  return kept;
}

}  // namespace eglider::plot
