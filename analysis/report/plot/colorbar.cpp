#include "analysis/report/plot/colorbar.h"

#include <algorithm>

#include "analysis/report/plot/heat_map_image.h"
#include "analysis/report/plot/number_format.h"
#include "analysis/report/plot/svg_text.h"
#include "analysis/report/plot/text_metrics.h"
#include "analysis/report/plot/ticks.h"

namespace eglider::plot {
namespace {

constexpr double kGapPx = 14.0;  // between the plot and the bar
constexpr double kBarPx = 14.0;
constexpr double kTickPx = 4.0;
constexpr int kTargetTicks = 6;
constexpr std::size_t kMostLevelTicks = 12;  // beyond this many band levels, nice ticks instead

ValueRange bar_range(const HeatMapMark& map) {
  if (map.band_levels.size() >= 2) {
    return {map.band_levels.front(), map.band_levels.back()};
  }
  return heat_map_range(map);
}

std::vector<double> bar_ticks(const HeatMapMark& map) {
  if (map.band_levels.size() >= 2 && map.band_levels.size() <= kMostLevelTicks) {
    return map.band_levels;
  }
  const ValueRange range = bar_range(map);
  return linear_ticks(range.lo, range.hi, kTargetTicks);
}

}  // namespace

const HeatMapMark* colorbar_map(const Figure& figure) {
  for (const Mark& mark : figure.marks) {
    if (const auto* map = std::get_if<HeatMapMark>(&mark)) {
      return map;
    }
  }
  return nullptr;
}

double colorbar_panel_width(const HeatMapMark& map) {
  double widest = 0.0;
  for (const std::string& label : format_tick_labels(bar_ticks(map))) {
    widest = std::max(widest, text_width_px(label, kTickFontPx));
  }
  const double label = map.colorbar_label.empty() ? 0.0 : 8.0 + kLabelFontPx;
  return kGapPx + kBarPx + kTickPx + 3.0 + widest + label + 6.0;
}

std::string render_colorbar(const HeatMapMark& map, double left, double top, double height,
                            const std::string& gradient_id) {
  const double bar_left = left + kGapPx;
  const ValueRange range = bar_range(map);
  // Value to pixel along the bar, the low end at the bottom.
  const auto y_of = [&](double value) {
    const double t = (value - range.lo) / (range.hi - range.lo);
    return (1.0 - t) * (top + height) + t * top;
  };
  const std::string x = svg_number(bar_left);
  const std::string w = svg_number(kBarPx);
  std::string svg = "<g class=\"colorbar\">";
  if (map.band_levels.size() >= 2) {
    const std::size_t bands = map.band_levels.size() - 1;
    for (std::size_t band = 0; band < bands; ++band) {
      const double y_top = y_of(map.band_levels[band + 1]);
      svg += "<rect x=\"" + x + "\" y=\"" + svg_number(y_top) + "\" width=\"" + w + "\" height=\"" +
             svg_number(y_of(map.band_levels[band]) - y_top) + "\" fill=\"" +
             hex(band_color(band, bands)) + "\"/>";
    }
  } else {
    // The gradient's stops are viridis's own anchors, so it interpolates as the heat map does.
    svg += "<defs><linearGradient id=\"" + gradient_id + "\" x1=\"0\" y1=\"1\" x2=\"0\" y2=\"0\">";
    for (std::size_t i = 0; i < kViridisAnchorCount; ++i) {
      svg += "<stop offset=\"" + svg_number(static_cast<double>(i) / (kViridisAnchorCount - 1), 4) +
             "\" stop-color=\"" + hex(viridis_anchor(i)) + "\"/>";
    }
    svg += "</linearGradient></defs><rect x=\"" + x + "\" y=\"" + svg_number(top) + "\" width=\"" +
           w + "\" height=\"" + svg_number(height) + "\" fill=\"url(#" + gradient_id + ")\"/>";
  }
  svg += "<rect x=\"" + x + "\" y=\"" + svg_number(top) + "\" width=\"" + w + "\" height=\"" +
         svg_number(height) + "\" fill=\"none\" stroke=\"#000\" stroke-width=\"0.6\"/>";

  const std::vector<double> ticks = bar_ticks(map);
  const std::vector<std::string> labels = format_tick_labels(ticks);
  const double tick_left = bar_left + kBarPx;
  double widest = 0.0;
  svg += "<g font-size=\"" + svg_number(kTickFontPx) + "\">";
  for (std::size_t i = 0; i < ticks.size(); ++i) {
    const double y = y_of(ticks[i]);
    svg += "<path d=\"M" + svg_number(tick_left) + " " + svg_number(y) + "h" + svg_number(kTickPx) +
           "\" stroke=\"#000\" stroke-width=\"0.8\"/>";
    svg += "<text x=\"" + svg_number(tick_left + kTickPx + 3.0) + "\" y=\"" +
           svg_number(y + 0.35 * kTickFontPx) + "\">" + escape_xml(labels[i]) + "</text>";
    widest = std::max(widest, text_width_px(labels[i], kTickFontPx));
  }
  svg += "</g>";
  if (!map.colorbar_label.empty()) {
    // Rotated to read upwards like the y label: the glyphs lie left of the baseline at label_x.
    const double label_x = tick_left + kTickPx + 3.0 + widest + 6.0 + kLabelFontPx;
    const double label_y = top + height / 2;
    svg += "<text transform=\"translate(" + svg_number(label_x) + " " + svg_number(label_y) +
           ") rotate(-90)\" text-anchor=\"middle\" font-size=\"" + svg_number(kLabelFontPx) +
           "\">" + escape_xml(map.colorbar_label) + "</text>";
  }
  return svg + "</g>";
}

}  // namespace eglider::plot
