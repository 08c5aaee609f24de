// Marching squares on closed forms: the circle x^2 + y^2 = r^2 to the linear-interpolation bound,
// both saddle cells, and cells with a NaN corner left out.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "analysis/report/plot/marching_squares.h"

namespace eglider::plot {
namespace {

constexpr double kPi = 3.14159265358979323846;

// f = x^2 + y^2 on [-2, 2]^2 with node spacing 0.1.
GridSamples paraboloid() {
  GridSamples grid{-2.0, 2.0, -2.0, 2.0, 41, 41, {}};
  for (int row = 0; row < grid.rows; ++row) {
    for (int column = 0; column < grid.columns; ++column) {
      const double x = grid_x(grid, column);
      const double y = grid_y(grid, row);
      grid.values.push_back(x * x + y * y);
    }
  }
  return grid;
}

// Shoelace area of a closed polyline.
double enclosed_area(const std::vector<ContourPoint>& points) {
  double twice = 0.0;
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    twice += points[i].x * points[i + 1].y - points[i + 1].x * points[i].y;
  }
  return std::abs(twice) / 2;
}

TEST_CASE("circle contour points lie inside the circle by at most h^2 / (4 r)") {
  // Along an edge f is quadratic with f'' = 2, so |f - L| <= h^2 / 4 for the linear interpolant
  // L; at the crossing L = r^2, so f = rho^2 lies in [r^2 - h^2/4, r^2] and
  // 0 <= r - rho <= h^2 / (4 (r + rho)) <= h^2 / (4 r).
  const GridSamples grid = paraboloid();
  const double h = 0.1;
  const double r = 1.234;
  const double bound = h * h / (4 * r);
  const double rounding = 1e-12;
  const std::vector<ContourSegment> segments = contour_segments(grid, r * r);
  REQUIRE(segments.size() > 40);
  double worst = 0.0;
  for (const ContourSegment& segment : segments) {
    for (const ContourPoint& p : {segment.a, segment.b}) {
      const double inside_by = r - std::hypot(p.x, p.y);
      CHECK(inside_by >= -rounding);
      CHECK(inside_by <= bound + rounding);
      worst = std::max(worst, inside_by);
    }
  }
  CHECK(worst > bound / 10);  // the bound is what the test exercises, not a slack one
}

TEST_CASE("the circle's segments join into one closed loop") {
  const GridSamples grid = paraboloid();
  const double r = 1.234;
  const std::vector<ContourLine> lines = contour_lines(grid, r * r);
  REQUIRE(lines.size() == 1);
  const ContourLine& loop = lines.front();
  CHECK(loop.closed);
  CHECK(loop.points.size() == contour_segments(grid, r * r).size() + 1);
  CHECK(loop.points.front().x == loop.points.back().x);
  CHECK(loop.points.front().y == loop.points.back().y);
  CHECK(enclosed_area(loop.points) == Approx(kPi * r * r).epsilon(0.01));
}

TEST_CASE("a contour that leaves the grid stays open") {
  const GridSamples grid = paraboloid();
  const std::vector<ContourLine> lines = contour_lines(grid, 2.5 * 2.5);  // r > 2: four arcs
  REQUIRE(lines.size() == 4);
  for (const ContourLine& line : lines) {
    CHECK_FALSE(line.closed);
  }
}

// One cell, corners bottom-left, bottom-right, top-right, top-left on [-1, 1]^2.
GridSamples one_cell(double bottom_left, double bottom_right, double top_right, double top_left) {
  return {-1.0, 1.0, -1.0, 1.0, 2, 2, {bottom_left, bottom_right, top_left, top_right}};
}

// Which quadrant the segment's midpoint lies in, as the corner it cuts off.
std::pair<int, int> quadrant(const ContourSegment& segment) {
  const double x = (segment.a.x + segment.b.x) / 2;
  const double y = (segment.a.y + segment.b.y) / 2;
  return {x > 0 ? 1 : -1, y > 0 ? 1 : -1};
}

TEST_CASE("saddle cells follow the centre value") {
  using Quadrants = std::vector<std::pair<int, int>>;
  // f = x y at the corners: bottom-left and top-right above zero. The centre mean is 0.
  const GridSamples saddle = one_cell(1.0, -1.0, 1.0, -1.0);
  SECTION("centre below the level: the above corners are cut off") {
    const auto segments = contour_segments(saddle, 0.5);
    REQUIRE(segments.size() == 2);
    CHECK(Quadrants{quadrant(segments[0]), quadrant(segments[1])} == Quadrants{{-1, -1}, {1, 1}});
    // Exact crossings of the bilinear corners: a quarter of the way along each edge.
    CHECK(segments[0].a.x == -1.0);
    CHECK(segments[0].a.y == -0.5);
    CHECK(segments[0].b.x == -0.5);
    CHECK(segments[0].b.y == -1.0);
  }
  SECTION("centre above the level: the below corners are cut off") {
    const auto segments = contour_segments(saddle, -0.5);
    REQUIRE(segments.size() == 2);
    CHECK(Quadrants{quadrant(segments[0]), quadrant(segments[1])} == Quadrants{{1, -1}, {-1, 1}});
  }
  SECTION("the mirrored saddle resolves the same way") {
    const GridSamples mirrored = one_cell(-1.0, 1.0, -1.0, 1.0);
    const auto below = contour_segments(mirrored, 0.5);
    REQUIRE(below.size() == 2);
    CHECK(Quadrants{quadrant(below[0]), quadrant(below[1])} == Quadrants{{1, -1}, {-1, 1}});
    const auto above = contour_segments(mirrored, -0.5);
    REQUIRE(above.size() == 2);
    CHECK(Quadrants{quadrant(above[0]), quadrant(above[1])} == Quadrants{{-1, -1}, {1, 1}});
  }
}

TEST_CASE("cells with a NaN corner contribute nothing and break the loop") {
  GridSamples grid = paraboloid();
  const double r = 1.234;
  const std::size_t whole = contour_segments(grid, r * r).size();
  // The node (1.2, 0): the circle crosses the cells on either side of it.
  const int column = 32;
  const int row = 20;
  grid.values[row * grid.columns + column] = std::numeric_limits<double>::quiet_NaN();
  const std::vector<ContourSegment> segments = contour_segments(grid, r * r);
  CHECK(segments.size() < whole);
  for (const ContourSegment& segment : segments) {
    for (const ContourPoint& p : {segment.a, segment.b}) {
      REQUIRE(std::isfinite(p.x));
      REQUIRE(std::isfinite(p.y));
      // No point strictly inside the four cells around the NaN node.
      CHECK_FALSE((std::abs(p.x - 1.2) < 0.1 - 1e-12 && std::abs(p.y) < 0.1 - 1e-12));
    }
  }
  const std::vector<ContourLine> lines = contour_lines(grid, r * r);
  REQUIRE(lines.size() == 1);
  CHECK_FALSE(lines.front().closed);
}

TEST_CASE("an all-NaN grid has no contours") {
  GridSamples grid{
      0.0, 1.0, 0.0, 1.0, 3, 3, std::vector<double>(9, std::numeric_limits<double>::quiet_NaN())};
  CHECK(contour_segments(grid, 0.0).empty());
  CHECK(contour_lines(grid, 0.0).empty());
}

TEST_CASE("malformed grids are refused") {
  CHECK_THROWS_AS(contour_segments(GridSamples{0.0, 1.0, 0.0, 1.0, 2, 2, {1.0, 2.0}}, 0.5),
                  std::invalid_argument);
  CHECK_THROWS_AS(contour_segments(GridSamples{0.0, 1.0, 0.0, 1.0, 1, 2, {1.0, 2.0}}, 0.5),
                  std::invalid_argument);
}

}  // namespace
}  // namespace eglider::plot
