#pragma once
// Main-body gravity (study eqs. 13-14). GravityModel is plain data so that spherical harmonics or
// a polyhedron can be added as further kinds without touching integrators or kernels.
#include "kernels/physics/hd.h"
#include "kernels/physics/vec3.h"

namespace eglider {

enum class GravityModelKind : int { kPointMass = 0 };

struct GravityModel {
  GravityModelKind kind;
  double mu_m3_s2;
};

EGLIDER_HD Vec3 point_mass_acceleration(double mu_m3_s2, Vec3 r) {
  const double r2 = dot(r, r);
  const double inv_r3 = 1.0 / (r2 * std::sqrt(r2));
  return (-mu_m3_s2 * inv_r3) * r;
}

// Gravity-gradient tensor d a_i / d r_j = mu / r^3 (3 r_hat r_hat^T - I); symmetric, trace 0.
EGLIDER_HD Mat3 point_mass_gradient(double mu_m3_s2, Vec3 r) {
  const double r2 = dot(r, r);
  const double scale = mu_m3_s2 / (r2 * std::sqrt(r2));
  const double c[3] = {r.x, r.y, r.z};
  Mat3 g;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      g.m[i][j] = scale * (3.0 * c[i] * c[j] / r2 - (i == j ? 1.0 : 0.0));
  return g;
}

// Potential energy per unit mass (m^2/s^2), negative: -mu / r.
EGLIDER_HD double point_mass_potential(double mu_m3_s2, Vec3 r) {
  return -mu_m3_s2 / norm(r);
}

EGLIDER_HD Vec3 gravity_acceleration(const GravityModel& gravity, Vec3 r) {
  return point_mass_acceleration(gravity.mu_m3_s2, r);
}
EGLIDER_HD Mat3 gravity_gradient(const GravityModel& gravity, Vec3 r) {
  return point_mass_gradient(gravity.mu_m3_s2, r);
}
EGLIDER_HD double gravity_potential(const GravityModel& gravity, Vec3 r) {
  return point_mass_potential(gravity.mu_m3_s2, r);
}

}  // namespace eglider
