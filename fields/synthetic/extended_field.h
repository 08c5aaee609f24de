#pragma once
// A spherically symmetric, nearly uniform radial field that ends at a radius r_e:
//   phi(r) = -E0 L ln(1 + exp((r_e - r)/L)),   dphi/dr = E0 / (1 + exp((r - r_e)/L)),
// so |E| = E0 well inside r_e, E0/2 at r_e, and it falls off as exp(-(r - r_e)/L) beyond (the
// softplus of a uniform field). It is the study-calibrated model's long-range part: the study's
// sunlit hover charges need |E| of about 0.2 V/m all the way out to the grid's edge
// (docs/synthetic-fields.md, "study-calibrated").
#include "fields/synthetic/screened_sphere.h"
#include "fields/synthetic/synthetic_model.h"

namespace eglider {

struct ExtendedFieldShape {
  double field_V_m;  // E0 >= 0; phi < 0 and rises outward
  double radius_m;   // r_e
  double falloff_m;  // L > 0
};

class ExtendedField {
 public:
  explicit ExtendedField(const ExtendedFieldShape& shape) : shape_(shape) {}
  RadialValue at(double r_m) const;              // phi and dphi/dr
  FieldPointValue evaluate(Vec3 r_ric_m) const;  // |r| > 0

 private:
  ExtendedFieldShape shape_;
};

}  // namespace eglider
