#include "analysis/report/plot/svg_path.h"

#include <cmath>

#include "analysis/report/plot/svg_text.h"

namespace eglider::plot {

std::string path_data(const std::vector<PixelPoint>& points, bool closed) {
  std::string data;
  data.reserve(points.size() * 12);
  for (std::size_t i = 0; i < points.size(); ++i) {
    data += i == 0 ? "M" : (i == 1 ? "L" : " ");
    data += svg_number(points[i].x) + " " + svg_number(points[i].y);
  }
  if (closed) {
    data += "Z";
  }
  return data;
}

std::string dash_attribute(Dash dash, double width_px) {
  switch (dash) {
    case Dash::kDashed:
      return " stroke-dasharray=\"" + svg_number(4 * width_px) + " " + svg_number(2.5 * width_px) +
             "\"";
    case Dash::kDotted:
      return " stroke-dasharray=\"" + svg_number(width_px) + " " + svg_number(2 * width_px) + "\"";
    case Dash::kSolid:
      break;
  }
  return "";
}

std::string marker_path(MarkerShape shape, double x, double y, double size_px) {
  const double r = size_px / 2;
  const auto n = [](double value) { return svg_number(value); };
  const auto move = [&](double px, double py) { return "M" + n(px) + " " + n(py); };
  switch (shape) {
    case MarkerShape::kCircle:
      return move(x - r, y) + "a" + n(r) + " " + n(r) + " 0 1 0 " + n(2 * r) + " 0a" + n(r) + " " +
             n(r) + " 0 1 0 " + n(-2 * r) + " 0Z";
    case MarkerShape::kSquare: {
      const double side = 0.9 * size_px;  // a square looks larger than a circle of equal width
      return move(x - side / 2, y - side / 2) + "h" + n(side) + "v" + n(side) + "h" + n(-side) +
             "Z";
    }
    case MarkerShape::kTriangleUp:
      return move(x, y - r) + "L" + n(x + r) + " " + n(y + 0.75 * r) + " " + n(x - r) + " " +
             n(y + 0.75 * r) + "Z";
    case MarkerShape::kTriangleDown:
      return move(x, y + r) + "L" + n(x + r) + " " + n(y - 0.75 * r) + " " + n(x - r) + " " +
             n(y - 0.75 * r) + "Z";
    case MarkerShape::kDiamond:
      return move(x, y - r) + "L" + n(x + 0.8 * r) + " " + n(y) + " " + n(x) + " " + n(y + r) +
             " " + n(x - 0.8 * r) + " " + n(y) + "Z";
    case MarkerShape::kCross: {
      const double d = r * std::sqrt(0.5);
      return move(x - d, y - d) + "L" + n(x + d) + " " + n(y + d) + move(x - d, y + d) + "L" +
             n(x + d) + " " + n(y - d);
    }
    case MarkerShape::kPlus:
      return move(x - r, y) + "h" + n(2 * r) + move(x, y - r) + "v" + n(2 * r);
  }
  return "";
}

std::string marker_paint(MarkerShape shape, Color color, bool filled) {
  // A cross and a plus are strokes; the other shapes are outlines to fill.
  if (shape == MarkerShape::kCross || shape == MarkerShape::kPlus) {
    return " fill=\"none\" stroke=\"" + hex(color) + "\" stroke-width=\"2\"";
  }
  if (filled) {
    return " fill=\"" + hex(color) + "\" stroke=\"#000\" stroke-width=\"0.8\"";
  }
  return " fill=\"none\" stroke=\"" + hex(color) + "\" stroke-width=\"1.5\"";
}

}  // namespace eglider::plot
