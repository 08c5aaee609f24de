#pragma once
// The two ways text reaches SVG markup: character data escaped for XML, and numbers written with
// just the precision a 96-dpi screen or a printer can show, to keep files small.
#include <string>
#include <string_view>

namespace eglider::plot {

// Escapes & < > " ' so the text is safe as character data and inside attribute values. Control
// characters that XML 1.0 forbids (all below U+0020 except tab, line feed and carriage return)
// become spaces; other bytes, UTF-8 included, pass through.
std::string escape_xml(std::string_view text);

// Fixed notation with at most `decimals` decimals, trailing zeros and a trailing point dropped,
// and "-0" written as "0": 12.34 -> "12.3", 3.0 -> "3". One decimal (a tenth of a pixel) is the
// default for coordinates.
std::string svg_number(double value, int decimals = 1);

}  // namespace eglider::plot
