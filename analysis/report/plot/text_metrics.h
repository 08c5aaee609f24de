#pragma once
// Text width without a font engine: the SVG names only a generic family, so the real glyphs are
// unknown; 0.6 em per character is a safe upper estimate for sans-serif digits and lower case,
// used only to reserve margins and size the legend.
#include <cstddef>
#include <string>

namespace eglider::plot {

inline double text_width_px(const std::string& text, double font_px) {
  std::size_t characters = 0;
  for (const char c : text) {
    // UTF-8 continuation bytes (10xxxxxx) belong to the character before them.
    characters += (static_cast<unsigned char>(c) & 0xc0) != 0x80 ? 1 : 0;
  }
  return 0.6 * font_px * static_cast<double>(characters);
}

constexpr double kTickFontPx = 11.0;
constexpr double kLabelFontPx = 12.0;
constexpr double kTitleFontPx = 14.0;
constexpr double kLegendFontPx = 11.0;

}  // namespace eglider::plot
