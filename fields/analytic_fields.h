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

struct NoField {
  EGLIDER_HD FieldSample sample(Vec3) const { return {{0.0, 0.0, 0.0}, 0.0, true}; }
};

// E constant everywhere; phi = -E . r, zero at the body centre.
struct UniformField {
  Vec3 e_field_V_m;
  EGLIDER_HD FieldSample sample(Vec3 r) const {
    return {e_field_V_m, -dot(e_field_V_m, r), true};
  }
};

}  // namespace eglider
