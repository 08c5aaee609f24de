#pragma once
// The downstream wake of the "pic-like" model (x > 0, the solar wind flows along +x):
//   phi = -D S(r) A(x) B(rho^2 / rho_c(x)^2),  rho^2 = y^2 + z^2,  rho_c = R + x tan(alpha)
// S = 1 - exp(-(r - R)/lambda) keeps the body's surface potential untouched; A = ramp(x/R)
// (1 - x/L)^3 starts at the terminator plane, is fully developed behind the body and fills in
// to 0 at x = L; B = (1 - q)^3 for q < 1 is deepest on the axis and vanishes at the Mach cone
// from the limb. Every factor is C2, so the whole term is C2.
#include "fields/synthetic/synthetic_model.h"

namespace eglider {

struct WakeShape {
  double depth_V;  // D >= 0; the wake potential is negative
  double cone_half_angle_rad;
  double length_m;        // L > R
  double body_radius_m;   // R
  double debye_length_m;  // lambda, of the surface factor S
};

class PlasmaWake {
 public:
  explicit PlasmaWake(const WakeShape& shape);
  FieldPointValue evaluate(Vec3 r_ric_m) const;  // |r| > 0

 private:
  WakeShape shape_;
  double tan_alpha_;
};

}  // namespace eglider
