#include "analysis/report/plot/legend.h"

#include <algorithm>

#include "analysis/report/plot/svg_path.h"
#include "analysis/report/plot/svg_text.h"
#include "analysis/report/plot/text_metrics.h"

namespace eglider::plot {
namespace {

constexpr double kPaddingPx = 6.0;
constexpr double kRowPx = 16.0;
constexpr double kSwatchPx = 20.0;
constexpr double kSwatchGapPx = 6.0;

struct EntriesOf {
  std::vector<LegendEntry>* entries;

  void add(const std::string& label, LegendEntry entry) const {
    if (!label.empty()) {
      entry.label = label;
      entries->push_back(std::move(entry));
    }
  }
  LegendEntry line(Color color, Dash dash, double width_px) const {
    LegendEntry entry;
    entry.swatch = Swatch::kLine;
    entry.color = color;
    entry.dash = dash;
    entry.width_px = width_px;
    return entry;
  }
  LegendEntry area(Color color, double opacity) const {
    LegendEntry entry;
    entry.swatch = Swatch::kArea;
    entry.color = color;
    entry.opacity = opacity;
    return entry;
  }
  LegendEntry dot(Color color, double opacity) const {
    LegendEntry entry;
    entry.swatch = Swatch::kDot;
    entry.color = color;
    entry.opacity = opacity;
    return entry;
  }

  void operator()(const LineMark& m) const { add(m.label, line(m.color, m.dash, m.width_px)); }
  void operator()(const StepMark& m) const { add(m.label, line(m.color, m.dash, m.width_px)); }
  void operator()(const BandMark& m) const { add(m.label, area(m.color, m.opacity)); }
  void operator()(const ScatterMark& m) const {
    if (m.category.empty()) {
      add(m.label, dot(m.color, m.opacity));
      return;
    }
    const std::size_t count = std::min(m.category_labels.size(), m.category_colors.size());
    for (std::size_t i = 0; i < count; ++i) {
      add(m.category_labels[i], dot(m.category_colors[i], m.opacity));
    }
  }
  void operator()(const HistogramMark& m) const { add(m.label, area(m.color, m.opacity)); }
  void operator()(const BarMark& m) const { add(m.label, area(m.color, 1.0)); }
  void operator()(const CircleMark& m) const { add(m.label, line(m.stroke, m.dash, m.width_px)); }
  void operator()(const MarkerMark& m) const {
    LegendEntry entry;
    entry.swatch = Swatch::kMarker;
    entry.color = m.color;
    entry.shape = m.shape;
    entry.filled = m.filled;
    add(m.label, entry);
  }
  void operator()(const TextMark&) const {}
  void operator()(const HeatMapMark&) const {}  // described by the colour bar
  void operator()(const CategoryMapMark& m) const {
    const std::size_t count = std::min(m.category_labels.size(), m.category_colors.size());
    for (std::size_t i = 0; i < count; ++i) {
      add(m.category_labels[i], area(m.category_colors[i], 1.0));
    }
  }
  void operator()(const ContourMark& m) const { add(m.label, line(m.color, m.dash, m.width_px)); }
};

std::string swatch(const LegendEntry& entry, double left, double middle) {
  const std::string color = hex(entry.color);
  switch (entry.swatch) {
    case Swatch::kLine:
      return "<path d=\"M" + svg_number(left) + " " + svg_number(middle) + "h" +
             svg_number(kSwatchPx) + "\" stroke=\"" + color + "\" stroke-width=\"" +
             svg_number(entry.width_px) + "\"" + dash_attribute(entry.dash, entry.width_px) + "/>";
    case Swatch::kArea:
      return "<rect x=\"" + svg_number(left) + "\" y=\"" + svg_number(middle - 5) + "\" width=\"" +
             svg_number(kSwatchPx) + "\" height=\"10\" fill=\"" + color + "\" fill-opacity=\"" +
             svg_number(entry.opacity, 2) + "\"/>";
    case Swatch::kMarker:
      return "<path d=\"" + marker_path(entry.shape, left + kSwatchPx / 2, middle, 9) + "\"" +
             marker_paint(entry.shape, entry.color, entry.filled) + "/>";
    case Swatch::kDot:
      return "<circle cx=\"" + svg_number(left + kSwatchPx / 2) + "\" cy=\"" + svg_number(middle) +
             "\" r=\"3.5\" fill=\"" + color + "\" fill-opacity=\"" + svg_number(entry.opacity, 2) +
             "\"/>";
  }
  return "";
}

}  // namespace

std::vector<LegendEntry> legend_entries(const Figure& figure) {
  std::vector<LegendEntry> entries;
  for (const Mark& mark : figure.marks) {
    std::visit(EntriesOf{&entries}, mark);
  }
  return entries;
}

LegendSize legend_size(const std::vector<LegendEntry>& entries) {
  if (entries.empty()) {
    return {};
  }
  double widest = 0.0;
  for (const LegendEntry& entry : entries) {
    widest = std::max(widest, text_width_px(entry.label, kLegendFontPx));
  }
  return {2 * kPaddingPx + kSwatchPx + kSwatchGapPx + widest,
          2 * kPaddingPx + kRowPx * static_cast<double>(entries.size())};
}

std::string render_legend(const std::vector<LegendEntry>& entries, double left, double top) {
  const LegendSize size = legend_size(entries);
  std::string svg = "<g class=\"legend\" font-size=\"" + svg_number(kLegendFontPx) + "\">";
  svg += "<rect x=\"" + svg_number(left) + "\" y=\"" + svg_number(top) + "\" width=\"" +
         svg_number(size.width_px) + "\" height=\"" + svg_number(size.height_px) +
         "\" fill=\"#fff\" fill-opacity=\"0.85\" stroke=\"#999\" stroke-width=\"0.5\"/>";
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const double middle = top + kPaddingPx + kRowPx * (static_cast<double>(i) + 0.5);
    const double swatch_left = left + kPaddingPx;
    svg += swatch(entries[i], swatch_left, middle);
    svg += "<text x=\"" + svg_number(swatch_left + kSwatchPx + kSwatchGapPx) + "\" y=\"" +
           svg_number(middle + 0.35 * kLegendFontPx) + "\">" + escape_xml(entries[i].label) +
           "</text>";
  }
  return svg + "</g>";
}

}  // namespace eglider::plot
