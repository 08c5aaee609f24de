#pragma once
// The convention every model with a body follows inside it: E = 0 and phi = the surface value
// along the same direction, so grid cells that straddle the surface interpolate between sane
// values instead of the (divergent) continuation of the outside solution.
#include "fields/synthetic/synthetic_model.h"

namespace eglider {

template <class Outside>
FieldPointValue with_body_interior(Vec3 r_ric_m, double body_radius_m, const Outside& outside) {
  const double r = norm(r_ric_m);
  if (r >= body_radius_m)
    return outside(r_ric_m);
  if (r > 0.0)
    return {{0.0, 0.0, 0.0}, outside((body_radius_m / r) * r_ric_m).potential_V};
  // The centre has no direction: take the mean of the sub-solar and anti-solar surface values
  // (it is 10 cells from the surface on the study grid, so no sampled cell sees it).
  const double sub = outside(Vec3{-body_radius_m, 0.0, 0.0}).potential_V;
  const double anti = outside(Vec3{body_radius_m, 0.0, 0.0}).potential_V;
  return {{0.0, 0.0, 0.0}, 0.5 * (sub + anti)};
}

}  // namespace eglider
