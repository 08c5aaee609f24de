#include "analysis/report/plot/render_axes.h"

#include <algorithm>

#include "analysis/report/plot/svg_text.h"
#include "analysis/report/plot/text_metrics.h"

namespace eglider::plot {
namespace {

constexpr double kMajorTickPx = 5.0;
constexpr double kMinorTickPx = 3.0;
constexpr double kTickLabelGapPx = 3.0;
constexpr double kEdgePx = 10.0;

bool inside(const Scale& scale, double value) {
  const double lo = std::min(scale.domain_lo, scale.domain_hi);
  const double hi = std::max(scale.domain_lo, scale.domain_hi);
  return value >= lo && value <= hi;
}

}  // namespace

std::string render_grid_lines(const Figure& figure, const PlotFrame& frame) {
  if (!figure.grid_lines) {
    return "";
  }
  std::string data;
  if (!frame.categorical_x) {
    for (const double tick : frame.x_ticks.major) {
      data += "M" + svg_number(to_pixel(frame.x, tick)) + " " + svg_number(frame.top) + "v" +
              svg_number(frame.height);
    }
  }
  for (const double tick : frame.y_ticks.major) {
    data += "M" + svg_number(frame.left) + " " + svg_number(to_pixel(frame.y, tick)) + "h" +
            svg_number(frame.width);
  }
  if (data.empty()) {
    return "";
  }
  return "<path d=\"" + data + "\" stroke=\"#e5e5e5\" stroke-width=\"1\"/>";
}

std::string render_axes(const Figure& figure, const PlotFrame& frame) {
  const double bottom = frame.top + frame.height;
  std::string svg = "<g class=\"axes\">";
  svg += "<rect x=\"" + svg_number(frame.left) + "\" y=\"" + svg_number(frame.top) + "\" width=\"" +
         svg_number(frame.width) + "\" height=\"" + svg_number(frame.height) +
         "\" fill=\"none\" stroke=\"#000\" stroke-width=\"0.8\"/>";

  std::string ticks;
  std::string labels;
  for (std::size_t i = 0; i < frame.x_ticks.major.size(); ++i) {
    const double x = to_pixel(frame.x, frame.x_ticks.major[i]);
    ticks += "M" + svg_number(x) + " " + svg_number(bottom) + "v" + svg_number(kMajorTickPx);
    labels += "<text x=\"" + svg_number(x) + "\" y=\"" +
              svg_number(bottom + kMajorTickPx + kTickLabelGapPx + kTickFontPx * 0.8) +
              "\" text-anchor=\"middle\">" + escape_xml(frame.x_ticks.labels[i]) + "</text>";
  }
  for (std::size_t i = 0; i < frame.y_ticks.major.size(); ++i) {
    const double y = to_pixel(frame.y, frame.y_ticks.major[i]);
    ticks += "M" + svg_number(frame.left) + " " + svg_number(y) + "h" + svg_number(-kMajorTickPx);
    labels += "<text x=\"" + svg_number(frame.left - kMajorTickPx - kTickLabelGapPx) + "\" y=\"" +
              svg_number(y + kTickFontPx * 0.35) + "\" text-anchor=\"end\">" +
              escape_xml(frame.y_ticks.labels[i]) + "</text>";
  }
  for (const double tick : frame.x_ticks.minor) {
    if (inside(frame.x, tick)) {
      ticks += "M" + svg_number(to_pixel(frame.x, tick)) + " " + svg_number(bottom) + "v" +
               svg_number(kMinorTickPx);
    }
  }
  for (const double tick : frame.y_ticks.minor) {
    if (inside(frame.y, tick)) {
      ticks += "M" + svg_number(frame.left) + " " + svg_number(to_pixel(frame.y, tick)) + "h" +
               svg_number(-kMinorTickPx);
    }
  }
  if (!ticks.empty()) {
    svg += "<path d=\"" + ticks + "\" stroke=\"#000\" stroke-width=\"0.8\"/>";
  }
  svg += "<g font-size=\"" + svg_number(kTickFontPx) + "\">" + labels + "</g>";

  if (!figure.x.label.empty()) {
    svg += "<text x=\"" + svg_number(frame.left + frame.width / 2) + "\" y=\"" +
           svg_number(figure.height_px - kEdgePx) + "\" text-anchor=\"middle\" font-size=\"" +
           svg_number(kLabelFontPx) + "\">" + escape_xml(figure.x.label) + "</text>";
  }
  if (!figure.y.label.empty()) {
    // Rotated to read upwards; the glyphs rise to the left of the baseline.
    svg += "<text transform=\"translate(" + svg_number(kEdgePx + kLabelFontPx) + " " +
           svg_number(frame.top + frame.height / 2) +
           ") rotate(-90)\" text-anchor=\"middle\" font-size=\"" + svg_number(kLabelFontPx) +
           "\">" + escape_xml(figure.y.label) + "</text>";
  }
  return svg + "</g>";
}

}  // namespace eglider::plot
