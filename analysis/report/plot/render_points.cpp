// Scatter dots, markers, text and circles.
#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include "analysis/report/plot/render_marks.h"
#include "analysis/report/plot/scatter_decimation.h"
#include "analysis/report/plot/svg_path.h"
#include "analysis/report/plot/svg_text.h"

namespace eglider::plot {

std::string render(const ScatterMark& mark, const PlotFrame& frame) {
  if (mark.x.size() != mark.y.size()) {
    throw std::invalid_argument("scatter: x and y differ in length");
  }
  if (!mark.category.empty() && mark.category.size() != mark.x.size()) {
    throw std::invalid_argument("scatter: need one category per point");
  }
  for (const int category : mark.category) {
    if (category < 0 || category >= static_cast<int>(mark.category_colors.size())) {
      throw std::invalid_argument("scatter: category " + std::to_string(category) +
                                  " has no colour");
    }
  }
  std::vector<std::size_t> placed;
  std::vector<int> placed_category;
  for (std::size_t i = 0; i < mark.x.size(); ++i) {
    if (on_scale(frame.x, mark.x[i]) && on_scale(frame.y, mark.y[i])) {
      placed.push_back(i);
      placed_category.push_back(mark.category.empty() ? 0 : mark.category[i]);
    }
  }
  std::map<int, std::string> dots_of;  // path data per category
  for (const std::size_t k : thin_scatter(placed_category, placed.size(), mark.max_points)) {
    const std::size_t i = placed[k];
    // A zero-length subpath with round caps is a dot: ~14 bytes a point against ~40 for a
    // <circle>.
    dots_of[placed_category[k]] += "M" + svg_number(to_pixel(frame.x, mark.x[i])) + " " +
                                   svg_number(to_pixel(frame.y, mark.y[i])) + "h0";
  }
  std::vector<std::pair<int, const std::string*>> groups;
  for (const auto& [category, data] : dots_of) {
    groups.push_back({category, &data});
  }
  // Largest first, so that rare categories are drawn on top.
  std::stable_sort(groups.begin(), groups.end(), [](const auto& a, const auto& b) {
    return a.second->size() > b.second->size();
  });
  std::string svg;
  for (const auto& [category, data] : groups) {
    const Color color = mark.category.empty() ? mark.color : mark.category_colors[category];
    svg += "<path d=\"" + *data + "\" fill=\"none\" stroke=\"" + hex(color) + "\" stroke-width=\"" +
           svg_number(2 * mark.radius_px) + "\" stroke-linecap=\"round\" stroke-opacity=\"" +
           svg_number(mark.opacity, 2) + "\"/>";
  }
  return svg;
}

std::string render(const MarkerMark& mark, const PlotFrame& frame) {
  std::string data;
  for (const auto& run : pixel_runs(mark.x, mark.y, frame, "markers")) {
    for (const PixelPoint& point : run) {
      data += marker_path(mark.shape, point.x, point.y, mark.size_px);
    }
  }
  if (data.empty()) {
    return "";
  }
  return "<path d=\"" + data + "\"" + marker_paint(mark.shape, mark.color, mark.filled) + "/>";
}

std::string render(const TextMark& mark, const PlotFrame& frame) {
  if (!on_scale(frame.x, mark.x) || !on_scale(frame.y, mark.y)) {
    return "";
  }
  return text_element(to_pixel(frame.x, mark.x) + mark.dx_px,
                      to_pixel(frame.y, mark.y) + mark.dy_px, mark.text, mark.anchor, mark.color,
                      mark.size_px, mark.halo);
}

std::string render(const CircleMark& mark, const PlotFrame& frame) {
  if (frame.x.kind != ScaleKind::kLinear || frame.y.kind != ScaleKind::kLinear) {
    throw std::invalid_argument("circle: needs linear axes");
  }
  if (!(mark.radius > 0.0) || !std::isfinite(mark.cx) || !std::isfinite(mark.cy)) {
    throw std::invalid_argument("circle: needs a finite centre and a positive radius");
  }
  const double cx = to_pixel(frame.x, mark.cx);
  const double cy = to_pixel(frame.y, mark.cy);
  const double rx = mark.radius * std::abs(pixels_per_unit(frame.x));
  const double ry = mark.radius * std::abs(pixels_per_unit(frame.y));
  std::string svg;
  if (svg_number(rx, 2) == svg_number(ry, 2)) {
    svg = "<circle cx=\"" + svg_number(cx) + "\" cy=\"" + svg_number(cy) + "\" r=\"" +
          svg_number(rx, 2) + "\"";
  } else {
    svg = "<ellipse cx=\"" + svg_number(cx) + "\" cy=\"" + svg_number(cy) + "\" rx=\"" +
          svg_number(rx, 2) + "\" ry=\"" + svg_number(ry, 2) + "\"";
  }
  if (mark.fill) {
    svg += " fill=\"" + hex(*mark.fill) + "\" fill-opacity=\"" + svg_number(mark.fill_opacity, 2) +
           "\"";
  } else {
    svg += " fill=\"none\"";
  }
  return svg + " stroke=\"" + hex(mark.stroke) + "\" stroke-width=\"" + svg_number(mark.width_px) +
         "\"" + dash_attribute(mark.dash, mark.width_px) + "/>";
}

}  // namespace eglider::plot
