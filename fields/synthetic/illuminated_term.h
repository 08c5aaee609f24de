#pragma once
// A radial profile weighted by the photoemission weight, phi = w(mu) f(h), h = |r| - R: the form
// of every sunlit-only term of the synthetic models. w = mu = n_hat . s_hat on the sunlit side
// (photoelectron density scales with the cosine of incidence, physics_refs.md 1a), 0 on the night
// side, joined by a C2 polynomial over 0 < mu < blend.
#include <algorithm>

#include "fields/synthetic/screened_sphere.h"
#include "fields/synthetic/synthetic_model.h"

namespace eglider {

struct IlluminationWeight {
  double w;
  double dw_dmu;
};
IlluminationWeight illumination_weight(double mu, double blend_mu);

// `profile(h)` returns f(h) and df/dh as a RadialValue. |r| > 0.
template <class Profile>
FieldPointValue illuminated_term(Vec3 r_ric_m, double body_radius_m, double blend_mu,
                                 const Profile& profile) {
  const double r = norm(r_ric_m);
  const Vec3 r_hat = (1.0 / r) * r_ric_m;
  const Vec3 s_hat{-1.0, 0.0, 0.0};
  const double mu = std::clamp(dot(r_hat, s_hat), -1.0, 1.0);
  const IlluminationWeight w = illumination_weight(mu, blend_mu);
  if (w.w == 0.0)
    return {{0.0, 0.0, 0.0}, 0.0};
  const RadialValue f = profile(r - body_radius_m);
  // grad mu = (s_hat - mu r_hat)/r.
  const Vec3 grad =
      (w.w * f.d_potential_dr_V_m) * r_hat + (f.potential_V * w.dw_dmu / r) * (s_hat - mu * r_hat);
  return {-grad, w.w * f.potential_V};
}

}  // namespace eglider
