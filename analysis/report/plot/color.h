#pragma once
// Colours readable by colour-blind readers: viridis for continuous data and the Okabe-Ito
// palette for categories.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace eglider::plot {

struct Color {
  std::uint8_t r = 0;
  std::uint8_t g = 0;
  std::uint8_t b = 0;
};

inline bool operator==(Color a, Color b) {
  return a.r == b.r && a.g == b.g && a.b == b.b;
}
inline bool operator!=(Color a, Color b) {
  return !(a == b);
}

// "#rrggbb", lower case.
std::string hex(Color color);

// Viridis (van der Walt and Smith, matplotlib, CC0) at t in [0, 1], clamped; NaN gives t = 0.
// Linear interpolation between every fifth entry of the published 256-entry table, which stays
// within 1/255 of the full table on every channel.
Color viridis(double t);
// The anchors themselves, so a colour bar can draw the map as a gradient with the same stops.
constexpr std::size_t kViridisAnchorCount = 52;
Color viridis_anchor(std::size_t index);

// The Okabe-Ito palette (Okabe and Ito 2008), ordered so the first few contrast most on white:
// blue, orange, bluish green, vermillion, reddish purple, sky blue, yellow, black. Wraps around.
constexpr std::size_t kOkabeItoCount = 8;
Color okabe_ito(std::size_t index);
// All eight, in that order: the default category colours.
std::vector<Color> okabe_ito_palette();

constexpr Color kBlack{0, 0, 0};
constexpr Color kWhite{255, 255, 255};
constexpr Color kGrey{153, 153, 153};

}  // namespace eglider::plot
