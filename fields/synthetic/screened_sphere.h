#pragma once
// Debye-Hueckel potential outside a sphere whose surface potential is sum a_l P_l(mu)
// (physics_refs.md section 2): phi = sum a_l k_l(r/lambda)/k_l(R/lambda) P_l(mu), with mu the
// cosine of the angle from s_hat = (-1, 0, 0) and k_l the modified spherical Bessel functions.
#include <vector>

#include "fields/synthetic/synthetic_model.h"

namespace eglider {

// phi and d phi / dr at one radius on one ray.
struct RadialValue {
  double potential_V;
  double d_potential_dr_V_m;
};

class ScreenedSphere {
 public:
  ScreenedSphere(std::vector<double> coefficients_V, double body_radius_m, double debye_length_m);

  // Valid for |r| >= R (the k_l ratios grow without bound inside).
  FieldPointValue evaluate(Vec3 r_ric_m) const;
  // On the sub-solar ray (mu = 1), at distance r from the centre.
  RadialValue subsolar(double r_m) const;

  const std::vector<double>& coefficients() const { return a_; }
  double body_radius_m() const { return radius_; }
  double debye_length_m() const { return lambda_; }

 private:
  struct Sums {
    double phi, d_phi_dr, d_phi_dmu;
  };
  Sums sums(double r, double mu) const;

  std::vector<double> a_;
  double radius_;
  double lambda_;
  std::vector<double> q_surface_;  // q_l(R/lambda) = k_l/k_{l-1}, l = 1 .. l_max + 1
};

}  // namespace eglider
