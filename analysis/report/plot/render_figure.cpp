#include "analysis/report/plot/render_figure.h"

#include <cstdint>
#include <cstdio>

#include "analysis/report/plot/colorbar.h"
#include "analysis/report/plot/legend.h"
#include "analysis/report/plot/plot_frame.h"
#include "analysis/report/plot/render_axes.h"
#include "analysis/report/plot/render_marks.h"
#include "analysis/report/plot/svg_text.h"
#include "analysis/report/plot/text_metrics.h"

namespace eglider::plot {
namespace {

constexpr double kLegendInsetPx = 8.0;

// Element ids for the clip path and gradient, unique within an HTML page that inlines many
// figures: a hash of what the figure draws. Figures that collide draw the same thing, so their
// clip paths and gradients are identical and either serves.
std::string figure_id(const std::string& body) {
  std::uint64_t hash = 14695981039346656037ull;  // FNV-1a
  for (const char c : body) {
    hash = (hash ^ static_cast<unsigned char>(c)) * 1099511628211ull;
  }
  char id[32];
  std::snprintf(id, sizeof id, "eglider-plot-%016llx", static_cast<unsigned long long>(hash));
  return id;
}

std::string legend_markup(const Figure& figure, const PlotFrame& frame) {
  const std::vector<LegendEntry> entries = legend_entries(figure);
  if (entries.empty() || figure.legend == LegendPosition::kNone) {
    return "";
  }
  const LegendSize size = legend_size(entries);
  const double right = frame.left + frame.width - kLegendInsetPx - size.width_px;
  const double left = frame.left + kLegendInsetPx;
  const double top = frame.top + kLegendInsetPx;
  const double bottom = frame.top + frame.height - kLegendInsetPx - size.height_px;
  switch (figure.legend) {
    case LegendPosition::kTopRight:
      return render_legend(entries, right, top);
    case LegendPosition::kTopLeft:
      return render_legend(entries, left, top);
    case LegendPosition::kBottomRight:
      return render_legend(entries, right, bottom);
    case LegendPosition::kBottomLeft:
      return render_legend(entries, left, bottom);
    case LegendPosition::kOutsideRight: {
      const HeatMapMark* map = colorbar_map(figure);
      const double panel = map ? colorbar_panel_width(*map) : 0.0;
      return render_legend(entries, frame.right_panel_left + panel + 12.0, frame.top);
    }
    case LegendPosition::kNone:
      break;
  }
  return "";
}

}  // namespace

std::string render_svg(const Figure& figure) {
  const PlotFrame frame = plot_frame(figure);
  std::string marks;
  for (const Mark& mark : figure.marks) {
    marks += render_mark(mark, frame);
  }
  const std::string id = figure_id(figure.title + marks);
  const std::string width = svg_number(figure.width_px);
  const std::string height = svg_number(figure.height_px);

  std::string svg = "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 " + width + " " +
                    height + "\" width=\"" + width + "\" height=\"" + height +
                    "\" role=\"img\" font-family=\"sans-serif\" font-size=\"" +
                    svg_number(kTickFontPx) + "\">";
  svg += "<title>" + escape_xml(figure.title.empty() ? "Plot" : figure.title) + "</title>";
  if (!figure.description.empty()) {
    svg += "<desc>" + escape_xml(figure.description) + "</desc>";
  }
  svg += "<rect width=\"" + width + "\" height=\"" + height + "\" fill=\"#fff\"/>";
  svg += "<defs><clipPath id=\"" + id + "-clip\"><rect x=\"" + svg_number(frame.left) + "\" y=\"" +
         svg_number(frame.top) + "\" width=\"" + svg_number(frame.width) + "\" height=\"" +
         svg_number(frame.height) + "\"/></clipPath></defs>";
  svg += render_grid_lines(figure, frame);
  svg += "<g clip-path=\"url(#" + id + "-clip)\">" + marks + "</g>";
  svg += render_axes(figure, frame);
  if (!figure.title.empty()) {
    svg += "<text x=\"" + svg_number(frame.left + frame.width / 2) + "\" y=\"" +
           svg_number(10.0 + kTitleFontPx) + "\" text-anchor=\"middle\" font-size=\"" +
           svg_number(kTitleFontPx) + "\" font-weight=\"bold\">" + escape_xml(figure.title) +
           "</text>";
  }
  if (const HeatMapMark* map = colorbar_map(figure)) {
    svg += render_colorbar(*map, frame.right_panel_left, frame.top, frame.height, id + "-bar");
  }
  svg += legend_markup(figure, frame);
  return svg + "</svg>\n";
}

}  // namespace eglider::plot
