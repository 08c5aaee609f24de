// Heat and category maps: one PNG image each (png_image.h says why), stretched over the cells.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "analysis/report/plot/heat_map_image.h"
#include "analysis/report/plot/render_marks.h"
#include "analysis/report/plot/svg_text.h"

namespace eglider::plot {
namespace {

struct Placement {
  double left, top, width, height;
  bool flip_x, flip_y;
};

// The cells' rectangle in pixels, half a node spacing beyond the outer nodes, and which way the
// grid runs on screen.
Placement placement(const GridSamples& grid, const PlotFrame& frame, const char* what) {
  if (frame.x.kind != ScaleKind::kLinear || frame.y.kind != ScaleKind::kLinear) {
    throw std::invalid_argument(std::string(what) + ": needs linear axes");
  }
  validate_grid(grid, what);
  const double half_dx = (grid.x_last - grid.x_first) / (grid.columns - 1) / 2;
  const double half_dy = (grid.y_last - grid.y_first) / (grid.rows - 1) / 2;
  const double x0 = to_pixel(frame.x, grid.x_first - half_dx);
  const double x1 = to_pixel(frame.x, grid.x_last + half_dx);
  const double y0 = to_pixel(frame.y, grid.y_first - half_dy);
  const double y1 = to_pixel(frame.y, grid.y_last + half_dy);
  return {std::min(x0, x1),  std::min(y0, y1), std::abs(x1 - x0),
          std::abs(y1 - y0), x0 > x1,          y0 > y1};
}

std::string image_element(const Placement& at, const IndexedImage& image) {
  // Cells stay sharp squares when scaled up: crisp-edges where pixelated is not understood.
  return "<image x=\"" + svg_number(at.left, 2) + "\" y=\"" + svg_number(at.top, 2) +
         "\" width=\"" + svg_number(at.width, 2) + "\" height=\"" + svg_number(at.height, 2) +
         "\" preserveAspectRatio=\"none\" "
         "style=\"image-rendering:crisp-edges;image-rendering:pixelated\" "
         "href=\"data:image/png;base64," +
         base64(encode_png(image)) + "\"/>";
}

}  // namespace

std::string render(const HeatMapMark& mark, const PlotFrame& frame) {
  const Placement at = placement(mark.grid, frame, "heat map");
  return image_element(at, heat_map_image(mark, at.flip_x, at.flip_y));
}

std::string render(const CategoryMapMark& mark, const PlotFrame& frame) {
  const Placement at = placement(mark.grid, frame, "category map");
  return image_element(at, category_map_image(mark, at.flip_x, at.flip_y));
}

}  // namespace eglider::plot
