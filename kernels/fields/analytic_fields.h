#pragma once
// Analytic electric fields. Every field type offers sample(r) -> FieldSample so the dynamics,
// templated on the field, run unchanged on gridded CPU fields and GPU textures.
#include "kernels/physics/hd.h"
#include "kernels/physics/vec3.h"

namespace eglider {

struct FieldSample {
  Vec3 e_field_V_m;
  double potential_V;
  bool inside_domain;
};

struct FieldGradientSample {
  FieldSample value;
  Mat3 grad_e_V_m2;  // G_e[i][j] = d E_i / d x_j, symmetrised (E = -grad phi is curl-free)
};

// Analytic fields fill all space: their domain never ends.
constexpr double kUnboundedDomain_m = 1e300;

struct NoField {
  EGLIDER_HD FieldSample sample(Vec3) const { return {{0.0, 0.0, 0.0}, 0.0, true}; }
  EGLIDER_HD FieldGradientSample sample_with_gradient(Vec3 r) const { return {sample(r), {}}; }
  EGLIDER_HD double domain_distance_m(Vec3) const { return kUnboundedDomain_m; }
};

// E constant everywhere; phi = -E . r, zero at the body centre.
struct UniformField {
  Vec3 e_field_V_m;
  EGLIDER_HD FieldSample sample(Vec3 r) const { return {e_field_V_m, -dot(e_field_V_m, r), true}; }
  EGLIDER_HD FieldGradientSample sample_with_gradient(Vec3 r) const { return {sample(r), {}}; }
  EGLIDER_HD double domain_distance_m(Vec3) const { return kUnboundedDomain_m; }
};

// The field-scale dispersion: every field type offers scaled(field, factor).
EGLIDER_HD NoField scaled(NoField field, double) {
  return field;
}
EGLIDER_HD UniformField scaled(UniformField field, double factor) {
  return {factor * field.e_field_V_m};
}

}  // namespace eglider
