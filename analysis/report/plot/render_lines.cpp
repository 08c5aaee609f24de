// Lines, steps, bands and contours: each one <path>, simplified to a quarter pixel.
#include <cmath>
#include <stdexcept>

#include "analysis/report/plot/marching_squares.h"
#include "analysis/report/plot/number_format.h"
#include "analysis/report/plot/render_marks.h"
#include "analysis/report/plot/svg_path.h"
#include "analysis/report/plot/svg_text.h"

namespace eglider::plot {
namespace {

std::string stroked_path(const std::string& data, Color color, double width_px, Dash dash) {
  if (data.empty()) {
    return "";
  }
  return "<path d=\"" + data + "\" fill=\"none\" stroke=\"" + hex(color) + "\" stroke-width=\"" +
         svg_number(width_px) + "\" stroke-linejoin=\"round\"" + dash_attribute(dash, width_px) +
         "/>";
}

std::string runs_data(const std::vector<std::vector<PixelPoint>>& runs) {
  std::string data;
  for (const auto& run : runs) {
    data += path_data(simplify_polyline(run, kSimplifyTolerancePx), false);
  }
  return data;
}

// The corners of a post step function: (x[i], y[i]) then (x[i + 1], y[i]) before the next one.
// A break in y (NaN) stays a break.
void expand_steps(const std::vector<double>& x, const std::vector<double>& y,
                  std::vector<double>* step_x, std::vector<double>* step_y) {
  for (std::size_t i = 0; i < x.size(); ++i) {
    step_x->push_back(x[i]);
    step_y->push_back(y[i]);
    if (i + 1 < x.size()) {
      step_x->push_back(x[i + 1]);
      step_y->push_back(y[i]);
    }
  }
}

}  // namespace

std::string render(const LineMark& mark, const PlotFrame& frame) {
  return stroked_path(runs_data(pixel_runs(mark.x, mark.y, frame, "line")), mark.color,
                      mark.width_px, mark.dash);
}

std::string render(const StepMark& mark, const PlotFrame& frame) {
  if (mark.x.size() != mark.y.size()) {
    throw std::invalid_argument("step line: x and y differ in length");
  }
  std::vector<double> x;
  std::vector<double> y;
  expand_steps(mark.x, mark.y, &x, &y);
  return stroked_path(runs_data(pixel_runs(x, y, frame, "step line")), mark.color, mark.width_px,
                      mark.dash);
}

std::string render(const BandMark& mark, const PlotFrame& frame) {
  if (mark.lower.size() != mark.x.size() || mark.upper.size() != mark.x.size()) {
    throw std::invalid_argument("band: x, lower and upper differ in length");
  }
  std::vector<double> x = mark.x;
  std::vector<double> lower = mark.lower;
  std::vector<double> upper = mark.upper;
  if (mark.steps) {
    x.clear();
    lower.clear();
    upper.clear();
    std::vector<double> unused;
    expand_steps(mark.x, mark.lower, &x, &lower);
    expand_steps(mark.x, mark.upper, &unused, &upper);
  }
  // A point missing from either edge breaks the band, so each run has both edges.
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!on_scale(frame.y, lower[i]) || !on_scale(frame.y, upper[i])) {
      lower[i] = upper[i] = NAN;
    }
  }
  const auto lower_runs = pixel_runs(x, lower, frame, "band");
  const auto upper_runs = pixel_runs(x, upper, frame, "band");
  std::string data;
  for (std::size_t r = 0; r < lower_runs.size(); ++r) {
    std::vector<PixelPoint> outline = simplify_polyline(upper_runs[r], kSimplifyTolerancePx);
    const std::vector<PixelPoint> bottom = simplify_polyline(lower_runs[r], kSimplifyTolerancePx);
    outline.insert(outline.end(), bottom.rbegin(), bottom.rend());
    data += path_data(outline, true);
  }
  if (data.empty()) {
    return "";
  }
  return "<path d=\"" + data + "\" fill=\"" + hex(mark.color) + "\" fill-opacity=\"" +
         svg_number(mark.opacity, 2) + "\" stroke=\"none\"/>";
}

std::string render(const ContourMark& mark, const PlotFrame& frame) {
  std::string svg;
  std::string labels;
  for (const double level : mark.levels) {
    std::string data;
    std::vector<PixelPoint> longest;
    for (const ContourLine& line : contour_lines(mark.grid, level)) {
      std::vector<double> x;
      std::vector<double> y;
      for (const ContourPoint& point : line.points) {
        x.push_back(point.x);
        y.push_back(point.y);
      }
      for (const auto& run : pixel_runs(x, y, frame, "contour")) {
        const std::vector<PixelPoint> simplified = simplify_polyline(run, kSimplifyTolerancePx);
        data += path_data(simplified, false);
        if (run.size() > longest.size()) {
          longest = run;
        }
      }
    }
    svg += stroked_path(data, mark.color, mark.width_px, mark.dash);
    if (mark.label_levels && !longest.empty()) {
      // One label per level, on its longest line, halfway along.
      const PixelPoint at = longest[longest.size() / 2];
      labels += text_element(at.x, at.y + 3.0, format_number(level, 3), TextAnchor::kMiddle,
                             mark.color, 9.0, true);
    }
  }
  return svg + labels;
}

}  // namespace eglider::plot
