#include "analysis/report/plot/scale.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace eglider::plot {

double to_pixel(const Scale& scale, double value) {
  double t;
  if (scale.kind == ScaleKind::kLog) {
    if (!(value > 0.0)) {
      return std::numeric_limits<double>::quiet_NaN();
    }
    t = (std::log(value) - std::log(scale.domain_lo)) /
        (std::log(scale.domain_hi) - std::log(scale.domain_lo));
  } else {
    t = (value - scale.domain_lo) / (scale.domain_hi - scale.domain_lo);
  }
  // This form of the interpolation returns the end pixels exactly at t = 0 and t = 1.
  return (1.0 - t) * scale.pixel_lo + t * scale.pixel_hi;
}

double pixels_per_unit(const Scale& scale) {
  if (scale.kind != ScaleKind::kLinear) {
    throw std::invalid_argument("pixels per unit: only a linear scale has one");
  }
  return (scale.pixel_hi - scale.pixel_lo) / (scale.domain_hi - scale.domain_lo);
}

bool on_scale(const Scale& scale, double value) {
  return std::isfinite(value) && (scale.kind == ScaleKind::kLinear || value > 0.0);
}

}  // namespace eglider::plot
