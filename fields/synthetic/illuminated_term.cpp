#include "fields/synthetic/illuminated_term.h"

namespace eglider {

IlluminationWeight illumination_weight(double mu, double blend_mu) {
  if (mu <= 0.0)
    return {0.0, 0.0};
  if (mu >= blend_mu)
    return {mu, 1.0};
  // blend * p(mu/blend), p(t) = 6t^3 - 8t^4 + 3t^5: value, slope and curvature match 0 at t = 0
  // and mu at t = 1, and p' > 0 in between.
  const double t = mu / blend_mu;
  const double t2 = t * t;
  return {blend_mu * t2 * t * (6.0 - 8.0 * t + 3.0 * t2), t2 * (18.0 - 32.0 * t + 15.0 * t2)};
}

}  // namespace eglider
