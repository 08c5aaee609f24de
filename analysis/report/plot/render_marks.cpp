#include "analysis/report/plot/render_marks.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "analysis/report/plot/svg_text.h"

namespace eglider::plot {

std::string render_mark(const Mark& mark, const PlotFrame& frame) {
  return std::visit([&](const auto& m) { return render(m, frame); }, mark);
}

std::vector<std::vector<PixelPoint>> pixel_runs(const std::vector<double>& x,
                                                const std::vector<double>& y,
                                                const PlotFrame& frame, const char* what) {
  if (x.size() != y.size()) {
    throw std::invalid_argument(std::string(what) + ": x and y differ in length");
  }
  // Far-off points are pulled in to a million pixels, where the clip path hides them anyway,
  // so that no coordinate overflows a renderer's single-precision floats.
  constexpr double kFarPx = 1e6;
  std::vector<std::vector<PixelPoint>> runs(1);
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!on_scale(frame.x, x[i]) || !on_scale(frame.y, y[i])) {
      if (!runs.back().empty()) {
        runs.emplace_back();
      }
      continue;
    }
    runs.back().push_back({std::clamp(to_pixel(frame.x, x[i]), -kFarPx, kFarPx),
                           std::clamp(to_pixel(frame.y, y[i]), -kFarPx, kFarPx)});
  }
  if (runs.back().empty()) {
    runs.pop_back();
  }
  return runs;
}

std::string text_element(double x, double y, const std::string& text, TextAnchor anchor,
                         Color color, double size_px, bool halo) {
  std::string svg = "<text x=\"" + svg_number(x) + "\" y=\"" + svg_number(y) + "\"";
  if (anchor == TextAnchor::kMiddle) {
    svg += " text-anchor=\"middle\"";
  } else if (anchor == TextAnchor::kEnd) {
    svg += " text-anchor=\"end\"";
  }
  if (color != kBlack) {
    svg += " fill=\"" + hex(color) + "\"";
  }
  svg += " font-size=\"" + svg_number(size_px) + "\"";
  if (halo) {
    // Light text (white contour labels) needs a dark halo; the Rec. 709 luma picks which.
    const double luma = 0.2126 * color.r + 0.7152 * color.g + 0.0722 * color.b;
    svg += std::string(" stroke=\"") + (luma > 140.0 ? "#000" : "#fff") +
           "\" stroke-width=\"3\" stroke-linejoin=\"round\" paint-order=\"stroke\"";
  }
  return svg + ">" + escape_xml(text) + "</text>";
}

}  // namespace eglider::plot
