// The SVG itself: well-formed with every mark kind, self-contained, escaped, and small for large
// data.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "analysis/report/plot/plot.h"
#include "analysis/report/plot/svg_text.h"
#include "tests/report/xml_check.h"

namespace eglider::plot {
namespace {

std::size_t count_of(const std::string& text, const std::string& what) {
  std::size_t count = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) {
    ++count;
  }
  return count;
}

void require_well_formed(const std::string& svg) {
  INFO(svg.substr(0, 2000));
  CHECK(testing::tag_balance_errors(svg).empty());
  if (testing::have_xmllint()) {
    CHECK(testing::xmllint_errors(svg).empty());
  } else {
    WARN("no " << testing::kXmllint << ": checked with the tag-balance checker only");
  }
}

// sin(3 x / w) cos(y / (2 w)) for the grid's half width w: about one wave across the grid.
GridSamples wave_grid(int columns, int rows, double x0, double x1, double y0, double y1) {
  GridSamples grid{x0, x1, y0, y1, columns, rows, {}};
  const double w = (x1 - x0) / 2;
  for (int row = 0; row < rows; ++row) {
    for (int column = 0; column < columns; ++column) {
      const double x = grid_x(grid, column);
      const double y = grid_y(grid, row);
      grid.values.push_back(std::sin(3 * x / w) * std::cos(0.5 * y / w));
    }
  }
  return grid;
}

// One of each mark on a categorical x axis (the bar chart's) from -0.5 to 2.5.
Figure every_mark_figure() {
  Figure figure;
  figure.title = "Every mark <kind> & more";
  figure.description = "A test figure with one mark of each kind.";
  figure.x.label = "category";
  figure.y.label = "value [m]";
  figure.legend = LegendPosition::kOutsideRight;

  HeatMapMark heat;
  heat.grid = wave_grid(30, 20, -0.45, 2.45, 0.2, 9.8);
  heat.grid.values[5] = std::nan("");
  heat.colorbar_label = "U [m^2/s^2]";
  figure.marks.push_back(heat);
  CategoryMapMark classes;
  classes.grid = {1.5, 2.4, 0.5, 2.0, 4, 3, {0, 1, 2, 1, 0, std::nan(""), 2, 1, 0, 1, 2, 9}};
  classes.category_labels = {"stable", "unstable", "escape"};
  figure.marks.push_back(classes);
  ContourMark contours;
  contours.grid = heat.grid;
  contours.levels = {-0.5, 0.0, 0.5};
  contours.label_levels = true;
  contours.label = "zero-velocity curves";
  figure.marks.push_back(contours);
  BarMark bars;
  bars.categories = {"held", "escaped", "impacted"};
  bars.values = {8.0, 1.5, 0.5};
  bars.colors = {okabe_ito(2), okabe_ito(1), okabe_ito(3)};
  bars.label = "outcomes";
  figure.marks.push_back(bars);
  HistogramMark histogram;
  histogram.edges = {-0.5, 0.0, 0.5, 1.0};
  histogram.counts = {1.0, 3.0, 2.0};
  histogram.label = "histogram";
  figure.marks.push_back(histogram);
  BandMark band;
  band.x = {0.0, 1.0, 2.0};
  band.lower = {6.0, 5.0, 4.0};
  band.upper = {7.0, 6.5, 6.0};
  band.steps = true;
  band.label = "95% band";
  figure.marks.push_back(band);
  StepMark steps;
  steps.x = {0.0, 1.0, 2.0};
  steps.y = {6.5, 5.8, 5.0};
  steps.label = "Kaplan-Meier";
  figure.marks.push_back(steps);
  LineMark line;
  line.x = {-0.4, 0.5, 1.0, 1.5, 2.4};
  line.y = {9.0, 8.0, std::nan(""), 8.5, 9.5};  // a gap
  line.dash = Dash::kDashed;
  line.label = "line with a gap";
  figure.marks.push_back(line);
  ScatterMark scatter;
  scatter.x = {0.1, 0.2, 0.3, 1.1, 1.2};
  scatter.y = {3.0, 3.5, 4.0, 3.0, 2.5};
  scatter.category = {0, 0, 1, 2, 0};
  scatter.category_labels = {"held", "escaped", "impacted"};
  figure.marks.push_back(scatter);
  CircleMark circle;
  circle.cx = 1.0;
  circle.cy = 5.0;
  circle.radius = 0.3;
  circle.fill = kGrey;
  circle.label = "asteroid";
  figure.marks.push_back(circle);
  for (const MarkerShape shape : {MarkerShape::kCircle, MarkerShape::kSquare,
                                  MarkerShape::kTriangleUp, MarkerShape::kTriangleDown,
                                  MarkerShape::kDiamond, MarkerShape::kCross, MarkerShape::kPlus}) {
    MarkerMark markers;
    markers.x = {0.3 * static_cast<int>(shape)};
    markers.y = {1.0};
    markers.shape = shape;
    markers.label = "marker " + std::to_string(static_cast<int>(shape));
    figure.marks.push_back(markers);
  }
  TextMark text;
  text.x = 2.0;
  text.y = 8.0;
  text.text = "L1 <saddle> & \"quoted\"";
  text.halo = true;
  figure.marks.push_back(text);
  return figure;
}

TEST_CASE("a figure with every mark kind is well-formed XML") {
  const std::string svg = render_svg(every_mark_figure());
  require_well_formed(svg);
  for (const char* element : {"<image", "<path", "<circle", "<text", "<linearGradient", "<clipPath",
                              "<title>", "<desc>"}) {
    CHECK(count_of(svg, element) > 0);
  }
}

TEST_CASE("the SVG is self-contained and scalable") {
  const std::string svg = render_svg(every_mark_figure());
  CHECK(svg.rfind("<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 640 400\"", 0) == 0);
  CHECK(count_of(svg, "http") == 1);  // the namespace name, which is never fetched
  CHECK(count_of(svg, "<script") == 0);
  CHECK(count_of(svg, "@import") == 0);
  CHECK(count_of(svg, "font-family=\"sans-serif\"") == 1);
  CHECK(count_of(svg, "href=\"data:image/png;base64,") == 2);
  // The clip path and gradient ids are each defined once.
  CHECK(count_of(svg, "-clip\"") == 1);
  CHECK(count_of(svg, "-bar\"") == 1);
}

TEST_CASE("text is escaped for XML") {
  CHECK(escape_xml("a<b & c>d \"q\" 'x'") == "a&lt;b &amp; c&gt;d &quot;q&quot; &apos;x&apos;");
  CHECK(escape_xml("bell\x07 tab\t") == "bell  tab\t");
  CHECK(escape_xml("\xce\x94v [m/s]") == "\xce\x94v [m/s]");  // UTF-8 passes through

  Figure figure;
  figure.title = "P(hold) < 1 & > 0";
  figure.x.label = "<x>";
  LineMark line;
  line.x = {0.0, 1.0};
  line.y = {0.0, 1.0};
  line.label = "a & b";
  figure.marks.push_back(line);
  const std::string svg = render_svg(figure);
  CHECK(count_of(svg, "<title>P(hold) &lt; 1 &amp; &gt; 0</title>") == 1);
  CHECK(count_of(svg, ">&lt;x&gt;</text>") == 1);
  CHECK(count_of(svg, ">a &amp; b</text>") == 1);
  require_well_formed(svg);
}

TEST_CASE("numbers are written with a tenth of a pixel") {
  CHECK(svg_number(12.34) == "12.3");
  CHECK(svg_number(3.0) == "3");
  CHECK(svg_number(-0.04) == "0");
  CHECK(svg_number(0.456, 2) == "0.46");
}

TEST_CASE("a hundred thousand scatter points make a small SVG") {
  Figure figure;
  ScatterMark scatter;
  for (int i = 0; i < 100000; ++i) {
    scatter.x.push_back(std::sin(i * 0.7) * 40);
    scatter.y.push_back(std::cos(i * 1.3) * 40);
    scatter.category.push_back(i % 5000 == 17 ? 1 : 0);  // 20 rare points
  }
  figure.marks.push_back(scatter);
  const std::string svg = render_svg(figure);
  CHECK(count_of(svg, "h0") == scatter.max_points);
  CHECK(svg.size() < 100 * 1024);
  // The rare category is drawn last, on top, with all of its points.
  const std::size_t last_dots = svg.rfind("stroke-linecap=\"round\"");
  const std::string rare_path = svg.substr(svg.rfind("<path d=\"", last_dots));
  CHECK(count_of(rare_path.substr(0, rare_path.find("/>")), "h0") == 20);
}

TEST_CASE("a 512 x 512 heat map and a 10^5-point curve make a small SVG") {
  Figure figure;
  HeatMapMark map;
  map.grid = wave_grid(512, 512, -300.0, 300.0, -300.0, 300.0);
  figure.marks.push_back(map);
  ContourMark contours;
  contours.grid = map.grid;
  contours.levels = {-0.5, 0.0, 0.5};
  figure.marks.push_back(contours);
  LineMark curve;
  for (int i = 0; i <= 100000; ++i) {
    curve.x.push_back(-300.0 + 600.0 * i / 100000);
    curve.y.push_back(200.0 * std::exp(-curve.x.back() * curve.x.back() / 20000.0));
  }
  figure.marks.push_back(curve);
  const std::string svg = render_svg(figure);
  CHECK(svg.size() < 300 * 1024);
  require_well_formed(svg);
}

TEST_CASE("an equal-aspect figure draws its circles round") {
  Figure figure;
  figure.equal_aspect = true;
  CircleMark asteroid;
  asteroid.radius = 14.0;
  figure.marks.push_back(asteroid);
  CircleMark hold;
  hold.radius = 50.0;
  hold.dash = Dash::kDashed;
  figure.marks.push_back(hold);
  ScatterMark finals;
  finals.x = {-120.0, 120.0};
  finals.y = {-30.0, 30.0};
  figure.marks.push_back(finals);
  const std::string svg = render_svg(figure);
  CHECK(count_of(svg, "<circle") == 2);
  CHECK(count_of(svg, "<ellipse") == 0);
}

TEST_CASE("malformed marks are refused with a message") {
  Figure figure;
  LineMark line;
  line.x = {0.0, 1.0};
  line.y = {0.0};
  figure.marks.push_back(line);
  CHECK_THROWS_WITH(render_svg(figure), Catch::Contains("x and y differ"));

  Figure log_map;
  log_map.x.scale = ScaleKind::kLog;
  HeatMapMark map;
  map.grid = {1.0, 10.0, 0.0, 1.0, 2, 2, {1.0, 2.0, 3.0, 4.0}};
  log_map.marks.push_back(map);
  CHECK_THROWS_WITH(render_svg(log_map), Catch::Contains("linear axes"));

  Figure bad_category;
  ScatterMark scatter;
  scatter.x = {0.0};
  scatter.y = {0.0};
  scatter.category = {8};
  bad_category.marks.push_back(scatter);
  CHECK_THROWS_WITH(render_svg(bad_category), Catch::Contains("no colour"));
}

}  // namespace
}  // namespace eglider::plot
