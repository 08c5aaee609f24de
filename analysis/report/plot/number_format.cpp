#include "analysis/report/plot/number_format.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace eglider::plot {
namespace {

constexpr double kLargeMagnitude = 1e5;
constexpr double kSmallMagnitude = 1e-3;

std::string trim_fraction_zeros(std::string number) {
  if (number.find('.') != std::string::npos) {
    number.erase(number.find_last_not_of('0') + 1);
    if (number.back() == '.') {
      number.pop_back();
    }
  }
  return number == "-0" ? "0" : number;
}

std::string fixed(double value, int decimals) {
  char text[512];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return trim_fraction_zeros(text);
}

// "2.50e-06" -> "2.5e-6": the mantissa without trailing zeros, the exponent without '+' or
// leading zeros.
std::string scientific(double value, int significant) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*e", significant - 1, value);
  const std::string printed = text;
  const std::size_t e = printed.find('e');
  const std::string mantissa = trim_fraction_zeros(printed.substr(0, e));
  const int exponent = std::atoi(printed.c_str() + e + 1);
  return mantissa + "e" + std::to_string(exponent);
}

bool writes_within(const std::string& label, double value, double tolerance) {
  return std::abs(std::strtod(label.c_str(), nullptr) - value) <= tolerance;
}

double smallest_spacing(std::vector<double> ticks) {
  std::sort(ticks.begin(), ticks.end());
  double spacing = 0.0;
  for (std::size_t i = 1; i < ticks.size(); ++i) {
    const double gap = ticks[i] - ticks[i - 1];
    if (gap > 0.0 && (spacing == 0.0 || gap < spacing)) {
      spacing = gap;
    }
  }
  return spacing;
}

bool wants_scientific(const std::vector<double>& ticks) {
  double largest = 0.0;
  double smallest_nonzero = 0.0;
  for (const double tick : ticks) {
    const double magnitude = std::abs(tick);
    largest = std::max(largest, magnitude);
    if (magnitude > 0.0 && (smallest_nonzero == 0.0 || magnitude < smallest_nonzero)) {
      smallest_nonzero = magnitude;
    }
  }
  if (largest >= kLargeMagnitude || (largest > 0.0 && largest < kSmallMagnitude)) {
    return true;
  }
  return smallest_nonzero > 0.0 && smallest_nonzero < kSmallMagnitude &&
         largest / smallest_nonzero >= 1e3;
}

}  // namespace

std::vector<std::string> format_tick_labels(const std::vector<double>& ticks) {
  double spacing = smallest_spacing(ticks);
  if (spacing == 0.0) {
    spacing = ticks.empty() ? 1.0 : std::max(std::abs(ticks.front()), 1e-300);
  }
  const double tolerance = spacing * 1e-6;
  constexpr int kMostDigits = 17;
  std::vector<std::string> labels;
  labels.reserve(ticks.size());
  if (wants_scientific(ticks)) {
    for (const double tick : ticks) {
      if (tick == 0.0) {
        labels.push_back("0");
        continue;
      }
      int significant = 1;
      while (significant < kMostDigits &&
             !writes_within(scientific(tick, significant), tick, tolerance)) {
        ++significant;
      }
      labels.push_back(scientific(tick, significant));
    }
    return labels;
  }
  int decimals = 0;
  while (decimals < kMostDigits && !std::all_of(ticks.begin(), ticks.end(), [&](double tick) {
           return writes_within(fixed(tick, decimals), tick, tolerance);
         })) {
    ++decimals;
  }
  for (const double tick : ticks) {
    labels.push_back(fixed(tick, decimals));
  }
  return labels;
}

std::string format_number(double value, int significant) {
  if (value == 0.0) {
    return "0";
  }
  if (!std::isfinite(value)) {
    return std::isnan(value) ? "NaN" : (value > 0 ? "inf" : "-inf");
  }
  const double magnitude = std::abs(value);
  if (magnitude >= kLargeMagnitude || magnitude < kSmallMagnitude) {
    return scientific(value, significant);
  }
  const int exponent = static_cast<int>(std::floor(std::log10(magnitude)));
  return fixed(value, std::max(0, significant - 1 - exponent));
}

}  // namespace eglider::plot
