#pragma once
// Ion focusing where the wake closes: ions deflected into the wake converge on the downstream
// axis and raise the potential there. An axisymmetric Gaussian hump about the Sun line,
//   phi = A exp(-(x - x_f)^2 / (2 s_x^2)) exp(-rho^2 / (2 s_rho^2)),  rho^2 = y^2 + z^2,
// smooth everywhere. The study-calibrated model places it so that E_x on the dark axis changes
// sign where the study's hover charge does (about 105 m; docs/synthetic-fields.md).
#include "fields/synthetic/synthetic_model.h"

namespace eglider {

struct IonFocusShape {
  double potential_V;  // A >= 0
  double center_x_m;   // x_f
  double length_m;     // s_x > 0
  double radius_m;     // s_rho > 0
};

class IonFocus {
 public:
  explicit IonFocus(const IonFocusShape& shape) : shape_(shape) {}
  FieldPointValue evaluate(Vec3 r_ric_m) const;

 private:
  IonFocusShape shape_;
};

}  // namespace eglider
