#include "fields/synthetic/extended_field.h"

#include <cmath>

namespace eglider {

RadialValue ExtendedField::at(double r_m) const {
  const double a = (shape_.radius_m - r_m) / shape_.falloff_m;
  // ln(1 + e^a) = max(a, 0) + ln(1 + e^-|a|) keeps both tails free of overflow and cancellation.
  const double softplus = std::fmax(a, 0.0) + std::log1p(std::exp(-std::fabs(a)));
  const double logistic = a >= 0.0 ? 1.0 / (1.0 + std::exp(-a)) : std::exp(a) / (1.0 + std::exp(a));
  return {-shape_.field_V_m * shape_.falloff_m * softplus, shape_.field_V_m * logistic};
}

FieldPointValue ExtendedField::evaluate(Vec3 r_ric_m) const {
  const double r = norm(r_ric_m);
  const RadialValue v = at(r);
  return {(-v.d_potential_dr_V_m / r) * r_ric_m, v.potential_V};
}

}  // namespace eglider
