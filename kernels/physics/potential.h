#pragma once
// Effective potential of the Clohessy-Wiltshire problem (study eq. 37), its gradient and Hessian,
// and the Jacobi integral. Convention: C = |v|^2 + 2 U is conserved; motion is confined to
// 2 U(r) <= C. Valid for the CW frame with a constant SRP acceleration (no shadow), where the
// dynamics are conservative; with a shadow model the SRP term is the local a_p . r, so grad U = 0
// is still the force balance but C is not conserved across the shadow edge. A non-spherical,
// rotating body is frozen at its t = 0 orientation: U is RIC-static only while the body turns
// slowly over the motion considered (docs/gravity.md, "Validity").
#include "kernels/physics/dynamics.h"

namespace eglider {

template <class Field>
EGLIDER_HD double effective_potential_m2_s2(const DynamicsModel& model, const Field& field,
                                            Vec3 r) {
  const double n = model.frame.orbit.mean_motion_rad_s;
  const Vec3 srp = srp_acceleration(model.srp, r, model.frame.orbit.semi_major_axis_m);
  return gravity_potential(model.gravity, model.frame, 0.0, r) -
         0.5 * n * n * (3.0 * r.x * r.x - r.z * r.z) +
         model.charge_to_mass_C_kg * field.sample(r).potential_V - dot(srp, r);
}

// grad U: minus the static acceleration in the rotating frame (all but Coriolis), so an
// equilibrium is exactly a point where the CW right-hand side vanishes at rest.
template <class Field>
EGLIDER_HD Vec3 potential_gradient_m_s2(const DynamicsModel& model, const Field& field, Vec3 r) {
  const double n = model.frame.orbit.mean_motion_rad_s;
  const Vec3 tidal{3.0 * n * n * r.x, 0.0, -n * n * r.z};
  return -(force_acceleration_m_s2(model, field, 0.0, r) + tidal);
}

// H = grad grad U (s^-2). SRP is uniform in the CW frame and adds nothing (the shadow edge, a
// discontinuity, is not differentiated). The field term uses the gradient of the interpolant.
template <class Field>
EGLIDER_HD Mat3 potential_hessian_s2(const DynamicsModel& model, const Field& field, Vec3 r) {
  const double n = model.frame.orbit.mean_motion_rad_s;
  const Mat3 g = gravity_gradient(model.gravity, model.frame, 0.0, r);
  const Mat3 grad_e = field.sample_with_gradient(r).grad_e_V_m2;
  const double tidal[3] = {3.0 * n * n, 0.0, -n * n};
  Mat3 h{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      h.m[i][j] =
          -(g.m[i][j] + model.charge_to_mass_C_kg * grad_e.m[i][j]) - (i == j ? tidal[i] : 0.0);
  return h;
}

template <class Field>
EGLIDER_HD double jacobi_constant_m2_s2(const DynamicsModel& model, const Field& field,
                                        const TranslationalState& s) {
  const Vec3 v = velocity_m_s(s);
  return dot(v, v) + 2.0 * effective_potential_m2_s2(model, field, position_m(s));
}

}  // namespace eglider
