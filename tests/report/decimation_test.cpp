// Keeping large data small: scatter thinning that spares rare categories, density binning, and
// polyline simplification within a quarter pixel.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "analysis/report/plot/polyline_simplify.h"
#include "analysis/report/plot/scatter_decimation.h"

namespace eglider::plot {
namespace {

TEST_CASE("thinning keeps every point of a rare category") {
  std::vector<int> category(100000, 0);
  for (std::size_t i = 0; i < 30; ++i) {
    category[i * 3000 + 7] = 1;  // 30 rare outcomes scattered through the samples
  }
  const std::vector<std::size_t> kept = thin_scatter(category, category.size(), 5000);
  CHECK(kept.size() == 5000);
  CHECK(std::is_sorted(kept.begin(), kept.end()));
  CHECK(std::adjacent_find(kept.begin(), kept.end()) == kept.end());
  const auto rare =
      std::count_if(kept.begin(), kept.end(), [&](std::size_t i) { return category[i] == 1; });
  CHECK(rare == 30);
}

TEST_CASE("thinning splits the budget evenly among large categories") {
  std::vector<int> category(9000);
  for (std::size_t i = 0; i < category.size(); ++i) {
    category[i] = i < 6000 ? 0 : (i < 8990 ? 1 : 2);  // 6000, 2990 and 10 points
  }
  const std::vector<std::size_t> kept = thin_scatter(category, category.size(), 1000);
  std::vector<int> per_category(3, 0);
  for (const std::size_t i : kept) {
    ++per_category[category[i]];
  }
  CHECK(per_category == std::vector<int>{495, 495, 10});
}

TEST_CASE("thinning takes evenly spaced points and keeps small sets whole") {
  CHECK(thin_scatter({}, 1000, 10) ==
        std::vector<std::size_t>{0, 100, 200, 300, 400, 500, 600, 700, 800, 900});
  CHECK(thin_scatter({}, 4, 10) == std::vector<std::size_t>{0, 1, 2, 3});
  CHECK_THROWS_AS(thin_scatter({}, 4, 0), std::invalid_argument);
  CHECK_THROWS_AS(thin_scatter({0, 1}, 3, 10), std::invalid_argument);
}

TEST_CASE("density binning counts each point at its nearest node") {
  const std::vector<double> x = {0.0, 0.1, 1.0, 1.0, 2.0, 5.0, std::nan("")};
  const std::vector<double> y = {0.0, -0.2, 1.0, 1.2, 2.0, 0.0, 0.0};
  const GridSamples density = scatter_density(x, y, 0.0, 2.0, 0.0, 2.0, 3, 3);
  CHECK(density.at(0, 0) == 2.0);
  CHECK(density.at(1, 1) == 2.0);
  CHECK(density.at(2, 2) == 1.0);
  CHECK(std::isnan(density.at(1, 0)));  // no points: transparent on a heat map
  double counted = 0.0;
  for (const double count : density.values) {
    counted += std::isnan(count) ? 0.0 : count;
  }
  CHECK(counted == 5.0);  // (5, 0) lies outside and NaN is not a position
}

TEST_CASE("simplification drops vertices that lie within the tolerance") {
  std::vector<PixelPoint> straight;
  for (int i = 0; i <= 1000; ++i) {
    straight.push_back({0.5 * i, 100.0 + 0.2 * i + 0.1 * std::sin(i)});
  }
  const std::vector<PixelPoint> kept = simplify_polyline(straight, kSimplifyTolerancePx);
  CHECK(kept.size() < 10);
  CHECK(kept.front().x == straight.front().x);
  CHECK(kept.back().x == straight.back().x);

  const std::vector<PixelPoint> zigzag = {{0, 0}, {1, 3}, {2, 0}, {3, 3}, {4, 0}};
  CHECK(simplify_polyline(zigzag, kSimplifyTolerancePx).size() == zigzag.size());
}

TEST_CASE("simplification keeps a closed loop's shape") {
  std::vector<PixelPoint> circle;
  for (int i = 0; i <= 3600; ++i) {
    const double angle = 2 * 3.14159265358979323846 * i / 3600;
    circle.push_back({100 + 50 * std::cos(angle), 100 + 50 * std::sin(angle)});
  }
  const std::vector<PixelPoint> kept = simplify_polyline(circle, kSimplifyTolerancePx);
  CHECK(kept.size() < 100);
  CHECK(kept.size() > 8);
  for (const PixelPoint& p : kept) {
    CHECK(std::hypot(p.x - 100, p.y - 100) == Approx(50.0).margin(1e-9));
  }
}

}  // namespace
}  // namespace eglider::plot
