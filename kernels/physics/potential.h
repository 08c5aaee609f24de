#pragma once
// Effective potential of the Clohessy-Wiltshire problem (study eq. 37) and the Jacobi integral.
// Convention: C = |v|^2 + 2 U is conserved; motion is confined to 2 U(r) <= C. Valid for the CW
// frame with a constant SRP acceleration (no shadow), where the dynamics are conservative.
#include "kernels/physics/dynamics.h"

namespace eglider {

template <class Field>
EGLIDER_HD double effective_potential_m2_s2(const DynamicsModel& model, const Field& field,
                                            Vec3 r) {
  const double n = model.frame.orbit.mean_motion_rad_s;
  const Vec3 srp = srp_acceleration(model.srp, r, model.frame.orbit.semi_major_axis_m);
  return gravity_potential(model.gravity, r) - 0.5 * n * n * (3.0 * r.x * r.x - r.z * r.z) +
         model.charge_to_mass_C_kg * field.sample(r).potential_V - dot(srp, r);
}

template <class Field>
EGLIDER_HD double jacobi_constant_m2_s2(const DynamicsModel& model, const Field& field,
                                        const TranslationalState& s) {
  const Vec3 v = velocity_m_s(s);
  return dot(v, v) + 2.0 * effective_potential_m2_s2(model, field, position_m(s));
}

}  // namespace eglider
