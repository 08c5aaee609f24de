#pragma once
// Pieces of SVG markup shared by the marks, the axes and the legend.
#include <string>
#include <vector>

#include "analysis/report/plot/marks.h"
#include "analysis/report/plot/polyline_simplify.h"

namespace eglider::plot {

// Path data "M x y L x y x y ...", with "Z" when closed.
std::string path_data(const std::vector<PixelPoint>& points, bool closed);

// ` stroke-dasharray="..."` scaled to the line width, or nothing for a solid line.
std::string dash_attribute(Dash dash, double width_px);

// Path data of one marker centred on (x, y), size_px across.
std::string marker_path(MarkerShape shape, double x, double y, double size_px);

// The fill and stroke attributes of a marker of this shape and colour.
std::string marker_paint(MarkerShape shape, Color color, bool filled);

}  // namespace eglider::plot
