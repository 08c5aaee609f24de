// Data-to-pixel mapping exact at the axis ends, axis domains from the data, and equal-aspect
// axes with equal metres per pixel.
#include <catch2/catch.hpp>

#include <cmath>

#include "analysis/report/plot/plot_frame.h"
#include "analysis/report/plot/scale.h"

namespace eglider::plot {
namespace {

TEST_CASE("scales map their domain ends to their pixel ends exactly") {
  const Scale linear{ScaleKind::kLinear, 0.1, 0.7, 37.3, 612.9};
  CHECK(to_pixel(linear, 0.1) == 37.3);
  CHECK(to_pixel(linear, 0.7) == 612.9);
  const Scale upward{ScaleKind::kLinear, -42.0, 112.0, 371.7, 18.1};
  CHECK(to_pixel(upward, -42.0) == 371.7);
  CHECK(to_pixel(upward, 112.0) == 18.1);
  CHECK(to_pixel(upward, 35.0) == Approx((371.7 + 18.1) / 2));
  const Scale log{ScaleKind::kLog, 1e-3, 1e2, 50.0, 550.0};
  CHECK(to_pixel(log, 1e-3) == 50.0);
  CHECK(to_pixel(log, 1e2) == 550.0);
  CHECK(to_pixel(log, 1.0) == Approx(350.0));
  CHECK(std::isnan(to_pixel(log, 0.0)));
  CHECK(std::isnan(to_pixel(log, -1.0)));
  CHECK(pixels_per_unit(upward) == Approx((18.1 - 371.7) / 154.0));
}

Figure scatter_figure(double x_half, double y_half) {
  Figure figure;
  ScatterMark points;
  points.x = {-x_half, x_half, 0.0};
  points.y = {-y_half, y_half, 0.0};
  figure.marks.push_back(points);
  return figure;
}

TEST_CASE("unset axis ends widen to nice ticks around the data") {
  Figure figure = scatter_figure(17.0, 0.42);
  const PlotFrame frame = plot_frame(figure);
  CHECK(frame.x.domain_lo == -20.0);
  CHECK(frame.x.domain_hi == 20.0);
  CHECK(frame.y.domain_lo == -0.6);
  CHECK(frame.y.domain_hi == 0.6);
  CHECK(frame.x.pixel_lo == frame.left);
  CHECK(frame.y.pixel_lo == frame.top + frame.height);  // y grows upwards
  CHECK(frame.x_ticks.labels.size() == frame.x_ticks.major.size());
}

TEST_CASE("set axis ends are kept as given") {
  Figure figure = scatter_figure(17.0, 0.42);
  figure.x.min = -17.5;
  figure.y.max = 0.43;
  const PlotFrame frame = plot_frame(figure);
  CHECK(frame.x.domain_lo == -17.5);
  CHECK(frame.x.domain_hi == 20.0);
  CHECK(frame.y.domain_hi == 0.43);
}

TEST_CASE("equal-aspect axes have equal metres per pixel and still hold the data") {
  for (const auto& [width, height] : {std::pair{640.0, 400.0}, std::pair{300.0, 600.0}}) {
    Figure figure = scatter_figure(20.0, 5.0);
    figure.width_px = width;
    figure.height_px = height;
    figure.equal_aspect = true;
    const PlotFrame frame = plot_frame(figure);
    const double x_metres_per_pixel = 1.0 / pixels_per_unit(frame.x);
    const double y_metres_per_pixel = -1.0 / pixels_per_unit(frame.y);
    CHECK(x_metres_per_pixel == Approx(y_metres_per_pixel).epsilon(1e-12));
    CHECK(frame.x.domain_lo <= -20.0);
    CHECK(frame.x.domain_hi >= 20.0);
    CHECK(frame.y.domain_lo <= -5.0);
    CHECK(frame.y.domain_hi >= 5.0);
  }
}

TEST_CASE("a log axis widens to decades and ignores values it cannot place") {
  Figure figure;
  LineMark line;
  line.x = {1.0, 2.0, 3.0, 4.0};
  line.y = {0.0, 3e-4, 0.02, 7.0};  // 0 cannot sit on a log axis
  figure.marks.push_back(line);
  figure.y.scale = ScaleKind::kLog;
  const PlotFrame frame = plot_frame(figure);
  CHECK(frame.y.domain_lo == 1e-4);
  CHECK(frame.y.domain_hi == 10.0);
  CHECK(frame.y_ticks.major.front() == 1e-4);
  CHECK_FALSE(frame.y_ticks.minor.empty());
}

TEST_CASE("a raster fits its axes to the cells exactly") {
  Figure figure;
  HeatMapMark map;
  map.grid = {-300.0, 300.0, -200.0, 200.0, 7, 5, std::vector<double>(35, 1.0)};
  figure.marks.push_back(map);
  const PlotFrame frame = plot_frame(figure);
  CHECK(frame.x.domain_lo == -350.0);  // half a 100 m spacing beyond the outer nodes
  CHECK(frame.x.domain_hi == 350.0);
  CHECK(frame.y.domain_lo == -250.0);
  CHECK(frame.y.domain_hi == 250.0);
}

TEST_CASE("a bar chart has a categorical x axis") {
  Figure figure;
  BarMark bars;
  bars.categories = {"held", "escaped", "impacted"};
  bars.values = {950.0, 30.0, 20.0};
  figure.marks.push_back(bars);
  const PlotFrame frame = plot_frame(figure);
  CHECK(frame.categorical_x);
  CHECK(frame.x.domain_lo == -0.5);
  CHECK(frame.x.domain_hi == 2.5);
  CHECK(frame.x_ticks.major == std::vector<double>{0.0, 1.0, 2.0});
  CHECK(frame.x_ticks.labels == bars.categories);
  CHECK(frame.y.domain_lo == 0.0);
}

TEST_CASE("figures that cannot be laid out are refused") {
  Figure figure = scatter_figure(1.0, 1.0);
  figure.x.scale = ScaleKind::kLog;
  figure.equal_aspect = true;
  CHECK_THROWS_AS(plot_frame(figure), std::invalid_argument);
  figure = scatter_figure(1.0, 1.0);
  figure.x.min = 2.0;
  figure.x.max = 1.0;
  CHECK_THROWS_AS(plot_frame(figure), std::invalid_argument);
  figure = scatter_figure(1.0, 1.0);
  figure.width_px = 60.0;
  CHECK_THROWS_AS(plot_frame(figure), std::invalid_argument);
}

}  // namespace
}  // namespace eglider::plot
