#pragma once
// A figure as one self-contained SVG document: no external fonts, images or scripts, a viewBox so
// it scales with the page, a <title> for screen readers. Ready to inline in HTML.
#include <string>

#include "analysis/report/plot/figure.h"

namespace eglider::plot {

// std::invalid_argument for a figure or mark that cannot be drawn (plot_frame.h, render_marks.h).
std::string render_svg(const Figure& figure);

}  // namespace eglider::plot
