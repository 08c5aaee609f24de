#pragma once
// Main-body gravity: the point mass (study eqs. 13-14) and the constant-density polyhedron
// (polyhedron.h). GravityModel is plain data; each kind has its own part of it.
#include <type_traits>

#include "kernels/physics/hd.h"
#include "kernels/physics/polyhedron.h"
#include "kernels/physics/vec3.h"

namespace eglider {

enum class GravityModelKind : int { kPointMass = 0, kPolyhedron = 1 };

struct GravityModel {
  GravityModelKind kind;
  double mu_m3_s2;             // every kind: G M (the polyhedron's is G rho V)
  PolyhedronModel polyhedron;  // kPolyhedron only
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

// The propagators take the kind as a template parameter, so that the point-mass kernels stay as
// they were (no branch on the kind in the right-hand side). The analyses, outside the hot loop,
// call the untemplated versions below, which branch on gravity.kind.
template <GravityModelKind Kind>
EGLIDER_HD Vec3 gravity_acceleration_of(const GravityModel& gravity, Vec3 r) {
  if constexpr (Kind == GravityModelKind::kPolyhedron)
    return polyhedron_acceleration(gravity.polyhedron, r);
  else
    return point_mass_acceleration(gravity.mu_m3_s2, r);
}

EGLIDER_HD Vec3 gravity_acceleration(const GravityModel& gravity, Vec3 r) {
  return gravity.kind == GravityModelKind::kPolyhedron
             ? gravity_acceleration_of<GravityModelKind::kPolyhedron>(gravity, r)
             : gravity_acceleration_of<GravityModelKind::kPointMass>(gravity, r);
}
EGLIDER_HD Mat3 gravity_gradient(const GravityModel& gravity, Vec3 r) {
  return gravity.kind == GravityModelKind::kPolyhedron ? polyhedron_gradient(gravity.polyhedron, r)
                                                       : point_mass_gradient(gravity.mu_m3_s2, r);
}
EGLIDER_HD double gravity_potential(const GravityModel& gravity, Vec3 r) {
  return gravity.kind == GravityModelKind::kPolyhedron
             ? polyhedron_potential_m2_s2(gravity.polyhedron, r)
             : point_mass_potential(gravity.mu_m3_s2, r);
}

// Height above the body's surface (m; negative inside): the sphere of body.radius for the point
// mass, the shape model for the polyhedron. Impact is altitude <= 0.
template <GravityModelKind Kind>
EGLIDER_HD double surface_altitude_m(const GravityModel& gravity, double body_radius_m, Vec3 r) {
  if constexpr (Kind == GravityModelKind::kPolyhedron)
    return polyhedron_signed_distance_m(gravity.polyhedron, r);
  else
    return norm(r) - body_radius_m;
}
EGLIDER_HD double surface_altitude_m(const GravityModel& gravity, double body_radius_m, Vec3 r) {
  return gravity.kind == GravityModelKind::kPolyhedron
             ? surface_altitude_m<GravityModelKind::kPolyhedron>(gravity, body_radius_m, r)
             : surface_altitude_m<GravityModelKind::kPointMass>(gravity, body_radius_m, r);
}

// Calls f(std::integral_constant<GravityModelKind, K>{}) for the model's kind K: the one place
// where host code turns the runtime kind into the propagators' template parameter.
template <class F>
decltype(auto) with_gravity_kind(GravityModelKind kind, F&& f) {
  if (kind == GravityModelKind::kPolyhedron)
    return f(std::integral_constant<GravityModelKind, GravityModelKind::kPolyhedron>{});
  return f(std::integral_constant<GravityModelKind, GravityModelKind::kPointMass>{});
}

}  // namespace eglider
