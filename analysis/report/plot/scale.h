#pragma once
// Data-to-pixel mapping of one axis.
namespace eglider::plot {

enum class ScaleKind { kLinear, kLog };

struct Scale {
  ScaleKind kind = ScaleKind::kLinear;
  double domain_lo = 0.0;  // data values, domain_lo != domain_hi (both > 0 on a log scale)
  double domain_hi = 1.0;
  double pixel_lo = 0.0;  // where domain_lo lands; pixel_hi < pixel_lo for an upward y axis
  double pixel_hi = 1.0;
};

// Exact at both ends: domain_lo maps to pixel_lo and domain_hi to pixel_hi bit for bit. Values
// <= 0 (and NaN) on a log scale give NaN, which the marks treat as a gap.
double to_pixel(const Scale& scale, double value);

// Pixels per data unit, signed (negative on an upward y axis); linear scales only.
double pixels_per_unit(const Scale& scale);

// Whether a value can be placed on the scale: finite, and positive on a log scale.
bool on_scale(const Scale& scale, double value);

}  // namespace eglider::plot
