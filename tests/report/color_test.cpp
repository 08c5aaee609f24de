// Colour maps: viridis against the published table, its lightness rising (readable in grey), and
// the Okabe-Ito palette.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>

#include "analysis/report/plot/color.h"

namespace eglider::plot {
namespace {

double luminance(Color c) {
  return 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b;
}

TEST_CASE("viridis ends at the published colours") {
  CHECK(hex(viridis(0.0)) == "#440154");
  CHECK(hex(viridis(1.0)) == "#fde725");
  CHECK(hex(viridis_anchor(0)) == "#440154");
  CHECK(hex(viridis_anchor(kViridisAnchorCount - 1)) == "#fde725");
}

TEST_CASE("viridis in between matches the published table") {
  // matplotlib's entries 64 (t = 64/255) and 128 (t = 128/255), to the nearest 8-bit level.
  const auto near = [](Color c, int r, int g, int b) {
    return std::abs(c.r - r) <= 1 && std::abs(c.g - g) <= 1 && std::abs(c.b - b) <= 1;
  };
  CHECK(near(viridis(64.0 / 255), 59, 82, 139));    // (0.229739, 0.322361, 0.545706)
  CHECK(near(viridis(128.0 / 255), 33, 145, 140));  // (0.127568, 0.566949, 0.550556)
}

TEST_CASE("viridis clamps and maps NaN to its low end") {
  CHECK(viridis(-3.0) == viridis(0.0));
  CHECK(viridis(7.0) == viridis(1.0));
  CHECK(viridis(std::nan("")) == viridis(0.0));
}

TEST_CASE("viridis grows lighter monotonically, so it reads in greyscale") {
  double previous = -1.0;
  for (int i = 0; i <= 255; ++i) {
    const double lightness = luminance(viridis(i / 255.0));
    CHECK(lightness >= previous - 0.5);  // within the rounding of 8-bit channels
    previous = lightness;
  }
  CHECK(luminance(viridis(1.0)) - luminance(viridis(0.0)) > 180.0);
}

TEST_CASE("the Okabe-Ito palette has its eight colours and wraps") {
  CHECK(hex(okabe_ito(0)) == "#0072b2");
  CHECK(hex(okabe_ito(1)) == "#e69f00");
  CHECK(hex(okabe_ito(2)) == "#009e73");
  CHECK(hex(okabe_ito(7)) == "#000000");
  CHECK(okabe_ito(kOkabeItoCount) == okabe_ito(0));
  CHECK(okabe_ito_palette().size() == kOkabeItoCount);
  CHECK(okabe_ito_palette()[3] == okabe_ito(3));
  for (std::size_t i = 0; i < kOkabeItoCount; ++i) {
    for (std::size_t j = i + 1; j < kOkabeItoCount; ++j) {
      CHECK(okabe_ito(i) != okabe_ito(j));
    }
  }
}

}  // namespace
}  // namespace eglider::plot
