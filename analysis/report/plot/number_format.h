#pragma once
// Numbers as people read them on a plot: tick labels that line up as a column, and single values
// (contour levels, bar values) in a few significant digits. Never "0.30000000000000004".
#include <string>
#include <vector>

namespace eglider::plot {

// One notation for the whole set, so the labels read as a column. Fixed notation with the
// fewest decimals that write every tick to within a millionth of the tick spacing, unless the
// ticks are large (some |t| >= 1e5), small (every |t| < 1e-3), or spread over decades below
// 1e-3 (log axes): then compact scientific, "2.5e-6", "1e5". Zero is always "0".
std::vector<std::string> format_tick_labels(const std::vector<double>& ticks);

// `significant` significant digits, trailing zeros dropped; scientific for |value| >= 1e5 or
// below 1e-3: 0.30000000000000004 -> "0.3", 42.0 -> "42", 1.234e-5 -> "1.23e-5".
std::string format_number(double value, int significant = 3);

}  // namespace eglider::plot
