#pragma once
// Solar radiation pressure: the flat-facet law (study eq. 24), the cannonball (eq. 25) and the
// main body's shadow (physics_refs section 3: cylindrical, and conical after Montenbruck & Gill).
#include <cmath>

#include "kernels/physics/constants.h"
#include "kernels/physics/hd.h"
#include "kernels/physics/vec3.h"

namespace eglider {

enum class ShadowModelKind : int { kNone = 0, kCylindrical = 1, kConical = 2 };

struct OpticalCoefficients {
  double absorbed;  // C_pa
  double specular;  // C_ps
  double diffuse;   // C_pd
};

struct SrpModel {
  bool enabled;
  // |a| at 1 AU for the cannonball: (Phi_1AU / c) pi R^2 (C_ps + 13/9 C_pd + C_pa) / M.
  double acceleration_1au_m_s2;
  ShadowModelKind shadow;
  double body_radius_m;
};

// In RIC the Sun lies along -x from the body, and sunlight travels along +x.
EGLIDER_HD Vec3 sun_direction_ric() {
  return {-1.0, 0.0, 0.0};
}

EGLIDER_HD double cannonball_factor(OpticalCoefficients c) {
  return c.specular + 13.0 / 9.0 * c.diffuse + c.absorbed;
}

// |a| at 1 AU of a sphere of radius R and mass M (study eq. 25):
// (Phi_1AU / c) pi R^2 (C_ps + 13/9 C_pd + C_pa) / M.
EGLIDER_HD double cannonball_acceleration_1au_m_s2(double flux_1au_W_m2, double radius_m,
                                                   double mass_kg, OpticalCoefficients c) {
  return flux_1au_W_m2 / constants::kSpeedOfLight_m_s * constants::kPi * radius_m * radius_m *
         cannonball_factor(c) / mass_kg;
}

// Force (N) on one flat facet of area A with outward normal n; s points toward the Sun.
EGLIDER_HD Vec3 facet_srp_force_N(double pressure_N_m2, double area_m2, Vec3 normal, Vec3 sun_dir,
                                  OpticalCoefficients c) {
  const double cos_a = dot(normal, sun_dir);
  if (cos_a <= 0.0)
    return {0.0, 0.0, 0.0};
  const double scale = -pressure_N_m2 * area_m2 * cos_a;
  return scale * ((2.0 * c.specular * cos_a + 2.0 / 3.0 * c.diffuse) * normal +
                  (c.diffuse + c.absorbed) * sun_dir);
}

EGLIDER_HD double cylindrical_shadow_factor(Vec3 r, Vec3 sun_dir, double body_radius_m) {
  const double along = dot(r, sun_dir);
  if (along >= 0.0)
    return 1.0;
  const Vec3 lateral = r - along * sun_dir;
  return norm(lateral) < body_radius_m ? 0.0 : 1.0;
}

// Fraction of the solar disc visible from r (1 = full sunlight), the Sun at distance d along
// sun_dir from the body centre.
EGLIDER_HD double conical_shadow_factor(Vec3 r, Vec3 sun_dir, double sun_distance_m,
                                        double body_radius_m) {
  const Vec3 to_sun = sun_distance_m * sun_dir - r;
  const double to_sun_m = norm(to_sun);
  const double r_m = norm(r);
  const double a = std::asin(constants::kSunRadius_m / to_sun_m);
  const double b = std::asin(body_radius_m / r_m);
  double cos_c = -dot(r, to_sun) / (r_m * to_sun_m);
  cos_c = cos_c > 1.0 ? 1.0 : (cos_c < -1.0 ? -1.0 : cos_c);
  const double c = std::acos(cos_c);
  if (c >= a + b)
    return 1.0;
  if (c < b - a)
    return 0.0;
  if (c < a - b)
    return 1.0 - b * b / (a * a);
  const double x = (c * c + a * a - b * b) / (2.0 * c);
  const double y = std::sqrt(a * a - x * x);
  const double overlap = a * a * std::acos(x / a) + b * b * std::acos((c - x) / b) - c * y;
  return 1.0 - overlap / (constants::kPi * a * a);
}

EGLIDER_HD double shadow_factor(const SrpModel& srp, Vec3 r, double sun_distance_m) {
  switch (srp.shadow) {
    case ShadowModelKind::kCylindrical:
      return cylindrical_shadow_factor(r, sun_direction_ric(), srp.body_radius_m);
    case ShadowModelKind::kConical:
      return conical_shadow_factor(r, sun_direction_ric(), sun_distance_m, srp.body_radius_m);
    case ShadowModelKind::kNone:
    default:
      return 1.0;
  }
}

// Cannonball acceleration (m/s^2) with the 1/d^2 flux scaling and the shadow factor applied.
EGLIDER_HD Vec3 srp_acceleration(const SrpModel& srp, Vec3 r, double sun_distance_m) {
  if (!srp.enabled)
    return {0.0, 0.0, 0.0};
  const double au_over_d = constants::kAstronomicalUnit_m / sun_distance_m;
  const double magnitude =
      srp.acceleration_1au_m_s2 * au_over_d * au_over_d * shadow_factor(srp, r, sun_distance_m);
  return (-magnitude) * sun_direction_ric();
}

}  // namespace eglider
