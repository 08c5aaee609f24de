#pragma once
// The colour bar beside a figure's first heat map: the colour map against the values, with
// ticks; for a banded map, one block per band with ticks at the band levels.
#include <string>

#include "analysis/report/plot/figure.h"

namespace eglider::plot {

// The heat map the colour bar describes, if the figure has one.
const HeatMapMark* colorbar_map(const Figure& figure);

// The room the bar, its tick labels and its label take right of the plot.
double colorbar_panel_width(const HeatMapMark& map);

// The bar spans top .. top + height at x = left; gradient_id names its <linearGradient> and must
// be unique within the page.
std::string render_colorbar(const HeatMapMark& map, double left, double top, double height,
                            const std::string& gradient_id);

}  // namespace eglider::plot
