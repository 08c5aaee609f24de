#include "fields/synthetic/sunlit_sheath.h"

#include <algorithm>
#include <cmath>

namespace eglider {

RadialValue SheathProfile::at(double height_m) const {
  const double e1 = std::exp(-height_m / length_m);
  const double e2 = e1 * e1;
  return {c1_V * e1 + c2_V * e2, -(c1_V * e1 + 2.0 * c2_V * e2) / length_m};
}

IlluminationWeight illumination_weight(double mu, double blend_mu) {
  if (mu <= 0.0)
    return {0.0, 0.0};
  if (mu >= blend_mu)
    return {mu, 1.0};
  // blend * p(mu/blend), p(t) = 6t^3 - 8t^4 + 3t^5: value, slope and curvature match 0 at t = 0
  // and mu at t = 1, and p' > 0 in between.
  const double t = mu / blend_mu;
  const double t2 = t * t;
  return {blend_mu * t2 * t * (6.0 - 8.0 * t + 3.0 * t2), t2 * (18.0 - 32.0 * t + 15.0 * t2)};
}

FieldPointValue SunlitSheath::evaluate(Vec3 r_ric_m) const {
  const double r = norm(r_ric_m);
  const Vec3 r_hat = (1.0 / r) * r_ric_m;
  const Vec3 s_hat{-1.0, 0.0, 0.0};
  const double mu = std::clamp(dot(r_hat, s_hat), -1.0, 1.0);
  const IlluminationWeight w = illumination_weight(mu, blend_);
  if (w.w == 0.0)
    return {{0.0, 0.0, 0.0}, 0.0};
  const RadialValue f = profile_.at(r - radius_);
  const Vec3 grad =
      (w.w * f.d_potential_dr_V_m) * r_hat + (f.potential_V * w.dw_dmu / r) * (s_hat - mu * r_hat);
  return {-grad, w.w * f.potential_V};
}

}  // namespace eglider
