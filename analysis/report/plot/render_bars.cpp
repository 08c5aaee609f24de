// Histograms and bar charts.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "analysis/report/plot/number_format.h"
#include "analysis/report/plot/render_marks.h"
#include "analysis/report/plot/svg_text.h"

namespace eglider::plot {
namespace {

// Where bars stand: zero on a linear axis, the bottom edge on a log one.
double bar_base_px(const PlotFrame& frame) {
  return frame.y.kind == ScaleKind::kLog ? frame.y.pixel_lo : to_pixel(frame.y, 0.0);
}

// Counts exactly ("98765", not "9.88e4"), other values in four significant digits.
std::string value_label(double value) {
  const bool whole = value == std::floor(value) && std::abs(value) < 1e15;
  return whole ? svg_number(value, 0) : format_number(value, 4);
}

std::string box(double x0, double x1, double y0, double y1) {
  return "M" + svg_number(x0) + " " + svg_number(y0) + "V" + svg_number(y1) + "H" + svg_number(x1) +
         "V" + svg_number(y0) + "Z";
}

}  // namespace

std::string render(const HistogramMark& mark, const PlotFrame& frame) {
  if (mark.edges.size() != mark.counts.size() + 1) {
    throw std::invalid_argument("histogram: need one more edge than counts");
  }
  if (!std::is_sorted(mark.edges.begin(), mark.edges.end())) {
    throw std::invalid_argument("histogram: edges must ascend");
  }
  const double base = bar_base_px(frame);
  std::string data;
  for (std::size_t i = 0; i < mark.counts.size(); ++i) {
    if (!on_scale(frame.y, mark.counts[i]) || mark.counts[i] == 0.0 ||
        !on_scale(frame.x, mark.edges[i]) || !on_scale(frame.x, mark.edges[i + 1])) {
      continue;
    }
    data += box(to_pixel(frame.x, mark.edges[i]), to_pixel(frame.x, mark.edges[i + 1]), base,
                to_pixel(frame.y, mark.counts[i]));
  }
  if (data.empty()) {
    return "";
  }
  // A thin white outline keeps neighbouring bins apart.
  return "<path d=\"" + data + "\" fill=\"" + hex(mark.color) + "\" fill-opacity=\"" +
         svg_number(mark.opacity, 2) + "\" stroke=\"#fff\" stroke-width=\"0.6\"/>";
}

std::string render(const BarMark& mark, const PlotFrame& frame) {
  if (mark.values.size() != mark.categories.size()) {
    throw std::invalid_argument("bars: need one value per category");
  }
  if (!mark.colors.empty() && mark.colors.size() != mark.categories.size()) {
    throw std::invalid_argument("bars: need one colour per category, or none");
  }
  constexpr double kBarWidth = 0.7;  // of a category's slot
  const double base = bar_base_px(frame);
  std::string svg;
  std::string labels;
  for (std::size_t i = 0; i < mark.values.size(); ++i) {
    if (!on_scale(frame.y, mark.values[i])) {
      continue;
    }
    const double centre = static_cast<double>(i);
    const double top = to_pixel(frame.y, mark.values[i]);
    const Color color = mark.colors.empty() ? mark.color : mark.colors[i];
    svg += "<path d=\"" +
           box(to_pixel(frame.x, centre - kBarWidth / 2), to_pixel(frame.x, centre + kBarWidth / 2),
               base, top) +
           "\" fill=\"" + hex(color) + "\"/>";
    if (mark.value_labels) {
      const double y = top <= base ? top - 4.0 : top + 12.0;  // above a bar, below a negative one
      labels += text_element(to_pixel(frame.x, centre), y, value_label(mark.values[i]),
                             TextAnchor::kMiddle, kBlack, 11.0, false);
    }
  }
  return svg + labels;
}

}  // namespace eglider::plot
