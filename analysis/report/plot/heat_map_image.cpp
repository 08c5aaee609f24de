#include "analysis/report/plot/heat_map_image.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace eglider::plot {
namespace {

constexpr int kContinuousLevels = 255;  // palette entries 0..254; entry 255 is for NaN

// Fills the image node by node: pixel (column, row) of the image takes palette_index of the
// grid node it shows.
template <typename PaletteIndex>
std::vector<std::uint8_t> pixels_of(const GridSamples& grid, bool flip_x, bool flip_y,
                                    PaletteIndex palette_index) {
  std::vector<std::uint8_t> pixels;
  pixels.reserve(grid.values.size());
  for (int image_row = 0; image_row < grid.rows; ++image_row) {
    const int row = flip_y ? grid.rows - 1 - image_row : image_row;
    for (int image_column = 0; image_column < grid.columns; ++image_column) {
      const int column = flip_x ? grid.columns - 1 - image_column : image_column;
      pixels.push_back(palette_index(grid.at(column, row)));
    }
  }
  return pixels;
}

}  // namespace

ValueRange heat_map_range(const HeatMapMark& map) {
  double lo = INFINITY;
  double hi = -INFINITY;
  for (const double value : map.grid.values) {
    if (std::isfinite(value)) {
      lo = std::min(lo, value);
      hi = std::max(hi, value);
    }
  }
  ValueRange range{map.value_min.value_or(lo), map.value_max.value_or(hi)};
  if (!std::isfinite(range.lo) || !std::isfinite(range.hi)) {
    range = {0.0, 1.0};
  }
  if (range.lo > range.hi) {
    throw std::invalid_argument("heat map: value_min is above value_max");
  }
  if (range.lo == range.hi) {
    range = {range.lo - 0.5, range.hi + 0.5};
  }
  return range;
}

Color band_color(std::size_t band, std::size_t band_count) {
  return viridis(band_count < 2 ? 0.5 : static_cast<double>(band) / (band_count - 1));
}

IndexedImage heat_map_image(const HeatMapMark& map, bool flip_x, bool flip_y) {
  validate_grid(map.grid, "heat map");
  IndexedImage image{map.grid.columns, map.grid.rows, {}, {}, -1};
  const std::vector<double>& levels = map.band_levels;
  std::uint8_t nan_index;
  if (levels.empty()) {
    for (int i = 0; i < kContinuousLevels; ++i) {
      image.palette.push_back(viridis(static_cast<double>(i) / (kContinuousLevels - 1)));
    }
    nan_index = kContinuousLevels;
    const ValueRange range = heat_map_range(map);
    image.pixels = pixels_of(map.grid, flip_x, flip_y, [&](double value) -> std::uint8_t {
      if (std::isnan(value)) {
        return nan_index;
      }
      const double t = std::clamp((value - range.lo) / (range.hi - range.lo), 0.0, 1.0);
      return static_cast<std::uint8_t>(std::lround(t * (kContinuousLevels - 1)));
    });
  } else {
    if (levels.size() < 2 || levels.size() > 255 || !std::is_sorted(levels.begin(), levels.end())) {
      throw std::invalid_argument("heat map: band_levels needs 2 to 255 ascending levels");
    }
    const std::size_t bands = levels.size() - 1;
    for (std::size_t band = 0; band < bands; ++band) {
      image.palette.push_back(band_color(band, bands));
    }
    nan_index = static_cast<std::uint8_t>(bands);
    image.pixels = pixels_of(map.grid, flip_x, flip_y, [&](double value) -> std::uint8_t {
      if (std::isnan(value)) {
        return nan_index;
      }
      const auto above = std::upper_bound(levels.begin(), levels.end(), value) - levels.begin();
      return static_cast<std::uint8_t>(
          std::clamp<std::ptrdiff_t>(above - 1, 0, static_cast<std::ptrdiff_t>(bands) - 1));
    });
  }
  image.palette.push_back(map.nan_color.value_or(kWhite));
  image.transparent_index = map.nan_color ? -1 : nan_index;
  return image;
}

IndexedImage category_map_image(const CategoryMapMark& map, bool flip_x, bool flip_y) {
  validate_grid(map.grid, "category map");
  if (map.category_colors.empty() || map.category_colors.size() > 255) {
    throw std::invalid_argument("category map: needs 1 to 255 category colours");
  }
  IndexedImage image{map.grid.columns, map.grid.rows, {}, map.category_colors, -1};
  const auto none = static_cast<std::uint8_t>(map.category_colors.size());
  image.palette.push_back(kWhite);
  image.transparent_index = none;
  image.pixels = pixels_of(map.grid, flip_x, flip_y, [&](double value) -> std::uint8_t {
    const bool is_category =
        std::isfinite(value) && value >= 0.0 && value < none && value == std::floor(value);
    return is_category ? static_cast<std::uint8_t>(value) : none;
  });
  return image;
}

}  // namespace eglider::plot
