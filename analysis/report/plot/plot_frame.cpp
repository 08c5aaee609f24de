#include "analysis/report/plot/plot_frame.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "analysis/report/plot/colorbar.h"
#include "analysis/report/plot/legend.h"
#include "analysis/report/plot/mark_extent.h"
#include "analysis/report/plot/number_format.h"
#include "analysis/report/plot/text_metrics.h"
#include "analysis/report/plot/ticks.h"

namespace eglider::plot {
namespace {

constexpr double kTickLengthPx = 5.0;
constexpr double kEdgePx = 10.0;  // figure border to the nearest text
constexpr double kTickLabelGapPx = 3.0;
constexpr double kSmallestPlotPx = 40.0;

struct Domain {
  double lo;
  double hi;
};

Domain axis_domain(const AxisSettings& axis, const Extent& data, bool tight, const char* name) {
  const bool log = axis.scale == ScaleKind::kLog;
  Domain domain = log ? Domain{1.0, 10.0} : Domain{0.0, 1.0};
  if (!data.empty) {
    domain = {data.lo, data.hi};
  }
  domain.lo = axis.min.value_or(domain.lo);
  domain.hi = axis.max.value_or(domain.hi);
  const std::string axis_name = name;
  if (log && !(domain.lo > 0.0 && domain.hi > 0.0)) {
    throw std::invalid_argument(axis_name + " axis: a log scale needs positive ends");
  }
  if (domain.lo > domain.hi || (axis.min && axis.max && domain.lo == domain.hi)) {
    throw std::invalid_argument(axis_name + " axis: min must be below max");
  }
  if (domain.lo == domain.hi) {  // a single data value: centre it
    if (log) {
      domain = {domain.lo / 2, domain.hi * 2};
    } else {
      const double half = domain.lo == 0.0 ? 1.0 : std::abs(domain.lo) * 0.1;
      domain = {domain.lo - half, domain.hi + half};
    }
  }
  if (tight) {
    return domain;
  }
  if (log) {
    Domain decades = domain;
    widen_to_decades(&decades.lo, &decades.hi);
    return {axis.min ? domain.lo : decades.lo, axis.max ? domain.hi : decades.hi};
  }
  const NiceRange nice = nice_range(domain.lo, domain.hi, axis.target_ticks);
  return {axis.min ? domain.lo : nice.lo, axis.max ? domain.hi : nice.hi};
}

AxisTicks axis_ticks(const Scale& scale, int target) {
  AxisTicks ticks;
  if (scale.kind == ScaleKind::kLog) {
    ticks.major = log_ticks(scale.domain_lo, scale.domain_hi, target);
    if (scale.domain_hi / scale.domain_lo >= 10.0) {
      ticks.minor = log_minor_ticks(scale.domain_lo, scale.domain_hi);
    }
  } else {
    ticks.major = linear_ticks(scale.domain_lo, scale.domain_hi, target);
  }
  ticks.labels = format_tick_labels(ticks.major);
  return ticks;
}

AxisTicks category_ticks(const BarMark& bars) {
  AxisTicks ticks;
  for (std::size_t i = 0; i < bars.categories.size(); ++i) {
    ticks.major.push_back(static_cast<double>(i));
  }
  ticks.labels = bars.categories;
  return ticks;
}

double widest_label(const AxisTicks& ticks) {
  double widest = 0.0;
  for (const std::string& label : ticks.labels) {
    widest = std::max(widest, text_width_px(label, kTickFontPx));
  }
  return widest;
}

// Widens the axis with fewer data units per pixel about its centre, so both have the same.
void equalise_aspect(PlotFrame* frame) {
  const double x_units = (frame->x.domain_hi - frame->x.domain_lo) / frame->width;
  const double y_units = (frame->y.domain_hi - frame->y.domain_lo) / frame->height;
  const auto widen = [](Scale* scale, double units_per_pixel, double pixels) {
    const double centre = (scale->domain_lo + scale->domain_hi) / 2;
    scale->domain_lo = centre - units_per_pixel * pixels / 2;
    scale->domain_hi = centre + units_per_pixel * pixels / 2;
  };
  if (x_units < y_units) {
    widen(&frame->x, y_units, frame->width);
  } else if (y_units < x_units) {
    widen(&frame->y, x_units, frame->height);
  }
}

}  // namespace

PlotFrame plot_frame(const Figure& figure) {
  if (figure.equal_aspect &&
      (figure.x.scale == ScaleKind::kLog || figure.y.scale == ScaleKind::kLog)) {
    throw std::invalid_argument("equal aspect needs linear x and y axes");
  }
  const DataExtent data = data_extent(figure);
  const bool tight = has_raster(figure);
  const BarMark* bars = categorical_bars(figure);

  PlotFrame frame;
  frame.categorical_x = bars != nullptr;
  const Domain x = axis_domain(figure.x, data.x, tight || bars, "x");
  const Domain y = axis_domain(figure.y, data.y, tight, "y");
  frame.x = {figure.x.scale, x.lo, x.hi, 0.0, 1.0};
  frame.y = {figure.y.scale, y.lo, y.hi, 0.0, 1.0};

  // Margins from the labels of the domain before any aspect widening; widening changes the
  // tick labels little, and the edge allowance absorbs the difference.
  const AxisTicks y_ticks = axis_ticks(frame.y, figure.y.target_ticks);
  const double left = kEdgePx + (figure.y.label.empty() ? 0.0 : kLabelFontPx + 8.0) +
                      widest_label(y_ticks) + kTickLabelGapPx + kTickLengthPx;
  const double top = figure.title.empty() ? kEdgePx + 4.0 : kEdgePx + kTitleFontPx + 12.0;
  const double bottom = kTickLengthPx + kTickLabelGapPx + kTickFontPx + kEdgePx +
                        (figure.x.label.empty() ? 0.0 : kLabelFontPx + 8.0);
  double right = kEdgePx + 8.0;  // room for half of the last x tick label
  if (const HeatMapMark* map = colorbar_map(figure)) {
    right += colorbar_panel_width(*map);
  }
  if (figure.legend == LegendPosition::kOutsideRight) {
    const LegendSize legend = legend_size(legend_entries(figure));
    right += legend.width_px > 0.0 ? legend.width_px + 12.0 : 0.0;
  }

  frame.left = left;
  frame.top = top;
  frame.width = figure.width_px - left - right;
  frame.height = figure.height_px - top - bottom;
  if (frame.width < kSmallestPlotPx || frame.height < kSmallestPlotPx) {
    throw std::invalid_argument("figure: too small for its margins, labels and legend");
  }
  if (figure.equal_aspect) {
    equalise_aspect(&frame);
  }
  frame.x.pixel_lo = frame.left;
  frame.x.pixel_hi = frame.left + frame.width;
  frame.y.pixel_lo = frame.top + frame.height;
  frame.y.pixel_hi = frame.top;
  frame.x_ticks = bars ? category_ticks(*bars) : axis_ticks(frame.x, figure.x.target_ticks);
  frame.y_ticks = axis_ticks(frame.y, figure.y.target_ticks);
  frame.right_panel_left = frame.left + frame.width;
  return frame;
}

}  // namespace eglider::plot
