#pragma once
// Heat maps travel inside the SVG as an indexed-colour PNG in a data: URI. One <rect> per cell
// would cost ~40 bytes a cell (10 MB for a 512 x 512 map); the deflated PNG of a smooth map is a
// few tens of kilobytes, and browsers and printers show it pixel for pixel.
#include <cstdint>
#include <string>
#include <vector>

#include "analysis/report/plot/color.h"

namespace eglider::plot {

struct IndexedImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels;  // palette indices, row-major, top row first
  std::vector<Color> palette;        // 1 to 256 colours
  int transparent_index = -1;        // this palette entry is drawn fully transparent; -1: none
};

// The PNG file, written by libpng: 8-bit palette colour type, a tRNS chunk when there is a
// transparent index, no filtering (indexed images gain nothing from it), zlib level 9.
// std::invalid_argument for an inconsistent image; std::runtime_error with libpng's message
// should libpng fail, as it does for more than a million pixels a row or a column (its limit).
std::vector<std::uint8_t> encode_png(const IndexedImage& image);

// Standard base64 (RFC 4648) with padding, no line breaks.
std::string base64(const std::vector<std::uint8_t>& bytes);

}  // namespace eglider::plot
