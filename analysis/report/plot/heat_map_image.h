#pragma once
// Heat and category maps as indexed images (png_image.h), one pixel per grid node.
#include <cstddef>

#include "analysis/report/plot/marks.h"
#include "analysis/report/plot/png_image.h"

namespace eglider::plot {

struct ValueRange {
  double lo = 0.0;
  double hi = 1.0;
};

// value_min / value_max, or the finite data's extent; widened by 0.5 either side when empty or a
// single value, so that a constant map still has a colour bar.
ValueRange heat_map_range(const HeatMapMark& map);

// Band b of band_count bands between a heat map's band_levels: viridis spread over the bands.
Color band_color(std::size_t band, std::size_t band_count);

// Continuous maps use 255 viridis levels, a quantisation below what the eye separates; banded
// maps one palette entry per band. Values outside the range take the end colour. flip_x / flip_y
// put the grid's last column / row first in the image, so that the image's top-left pixel is the
// node the axes draw at the top left.
IndexedImage heat_map_image(const HeatMapMark& map, bool flip_x, bool flip_y);
IndexedImage category_map_image(const CategoryMapMark& map, bool flip_x, bool flip_y);

}  // namespace eglider::plot
