#include "fields/synthetic/screened_sphere.h"

#include <algorithm>
#include <cmath>

namespace eglider {

// k_l itself overflows for large l at small r/lambda (k_l ~ (2l-1)!!/x^(l+1)), so the series
// carries only ratios: q_l = k_l/k_{l-1} obeys q_1 = 1 + 1/x, q_{l+1} = 1/q_l + (2l+1)/x (the
// stable upward recurrence divided through, all terms positive), and
// k_l(x)/k_l(X) = [k_0(x)/k_0(X)] prod_{j<=l} q_j(x)/q_j(X), each factor below 1 for x > X.
ScreenedSphere::ScreenedSphere(std::vector<double> coefficients_V, double body_radius_m,
                               double debye_length_m)
    : a_(std::move(coefficients_V)), radius_(body_radius_m), lambda_(debye_length_m) {
  const int l_max = static_cast<int>(a_.size()) - 1;
  const double x = radius_ / lambda_;
  q_surface_.assign(l_max + 2, 0.0);
  double q = 1.0 + 1.0 / x;
  for (int l = 1; l <= l_max + 1; ++l) {
    if (l > 1)
      q = 1.0 / q + (2.0 * l - 1.0) / x;
    q_surface_[l] = q;
  }
}

ScreenedSphere::Sums ScreenedSphere::sums(double r, double mu) const {
  const int l_max = static_cast<int>(a_.size()) - 1;
  const double x = r / lambda_;
  double ratio = radius_ / r * std::exp(-(r - radius_) / lambda_);
  double q = 1.0 + 1.0 / x;  // q_{l+1}(x) at the top of iteration l
  double p_previous = 0.0, p = 1.0, dp_previous = 0.0, dp = 0.0;
  Sums s{0.0, 0.0, 0.0};
  for (int l = 0; l <= l_max; ++l) {
    if (l > 0)
      q = 1.0 / q + (2.0 * l + 1.0) / x;
    // k_l'/k_l = l/x - q_{l+1}.
    const double term = a_[l] * ratio;
    s.phi += term * p;
    s.d_phi_dr += term * (l / x - q) / lambda_ * p;
    s.d_phi_dmu += term * dp;
    ratio *= q / q_surface_[l + 1];
    // Terms only shrink from here on; stopping also keeps denormals out of far-field sums.
    if (ratio < 1e-280)
      break;
    const double p_next = l == 0 ? mu : ((2.0 * l + 1.0) * mu * p - l * p_previous) / (l + 1.0);
    // P'_{l+1} = P'_{l-1} + (2l+1) P_l has no pole singularity, unlike (1 - mu^2) forms.
    const double dp_next = dp_previous + (2.0 * l + 1.0) * p;
    p_previous = p;
    p = p_next;
    dp_previous = dp;
    dp = dp_next;
  }
  return s;
}

FieldPointValue ScreenedSphere::evaluate(Vec3 r_ric_m) const {
  const double r = norm(r_ric_m);
  const Vec3 r_hat = (1.0 / r) * r_ric_m;
  const Vec3 s_hat{-1.0, 0.0, 0.0};
  const double mu = std::clamp(dot(r_hat, s_hat), -1.0, 1.0);
  const Sums s = sums(r, mu);
  // grad mu = (s_hat - mu r_hat)/r.
  const Vec3 grad = s.d_phi_dr * r_hat + (s.d_phi_dmu / r) * (s_hat - mu * r_hat);
  return {-grad, s.phi};
}

RadialValue ScreenedSphere::subsolar(double r_m) const {
  const Sums s = sums(r_m, 1.0);
  return {s.phi, s.d_phi_dr};
}

}  // namespace eglider
