#pragma once
// The rotating body: its body-fixed frame from IAU-style rotational elements (study Table 2),
// composed with the heliocentric orbit to give the body-fixed <-> RIC rotation at each time, so
// that a non-spherical gravity field turns with the body while the plasma field stays in RIC.
//
// Frames (passive rotations, R_x(a), R_z(a) turn the axes by a):
//   body from ICRF:     R_z(W) R_x(90 deg - DE) R_z(90 deg + RA)   (IAU; W = W0 + W_dot d)
//   ecliptic from ICRF: R_x(eps), eps = the J2000 obliquity
//   RIC from ecliptic:  R_z(theta), theta the true anomaly: the orbit lies in the ecliptic with
//                       its perihelion toward the vernal equinox (docs/physics.md states this).
#include <cmath>

#include "kernels/physics/constants.h"
#include "kernels/physics/hd.h"
#include "kernels/physics/orbit.h"
#include "kernels/physics/vec3.h"

namespace eglider {

// J2000 obliquity of the ecliptic, 84381.448 arcsec (IAU 1976), in rad.
inline constexpr double kObliquityJ2000_rad = 84381.448 / 3600.0 * constants::kPi / 180.0;

struct BodyRotation {
  Mat3 equator_from_ecliptic;    // R_x(90 - DE) R_z(90 + RA) R_x(-eps): the body frame at W = 0
  double prime_meridian_t0_rad;  // W at the campaign's t = 0
  double rate_rad_s;             // W_dot
};

EGLIDER_HD Mat3 rotation_x(double angle_rad) {
  const double c = std::cos(angle_rad), s = std::sin(angle_rad);
  return Mat3{{{1.0, 0.0, 0.0}, {0.0, c, s}, {0.0, -s, c}}};
}
EGLIDER_HD Mat3 rotation_z(double angle_rad) {
  const double c = std::cos(angle_rad), s = std::sin(angle_rad);
  return Mat3{{{c, s, 0.0}, {-s, c, 0.0}, {0.0, 0.0, 1.0}}};
}

// From the rotational elements in degrees and deg/day; `epoch_offset_days` is the campaign's
// t = 0 minus the epoch at which W0 is given (days). HD so that a sample with dispersed elements
// can build its own.
EGLIDER_HD BodyRotation make_body_rotation(double spin_axis_ra_deg, double spin_axis_dec_deg,
                                           double prime_meridian_deg, double rate_deg_per_day,
                                           double epoch_offset_days) {
  const double deg = constants::kPi / 180.0;
  const double rate_rad_s = rate_deg_per_day * deg / constants::kSecondsPerDay;
  const Mat3 equator_from_icrf =
      rotation_x((90.0 - spin_axis_dec_deg) * deg) * rotation_z((90.0 + spin_axis_ra_deg) * deg);
  return {equator_from_icrf * rotation_x(-kObliquityJ2000_rad),
          prime_meridian_deg * deg + rate_deg_per_day * deg * epoch_offset_days, rate_rad_s};
}

// The RIC frame's angle about the orbit normal at t: the true anomaly (mean anomaly for e = 0).
EGLIDER_HD double ric_frame_angle_rad(const HeliocentricOrbit& orbit, double t_s) {
  const double mean_anomaly = orbit.mean_anomaly0_rad + orbit.mean_motion_rad_s * t_s;
  if (orbit.eccentricity == 0.0)
    return mean_anomaly;
  return true_from_eccentric_anomaly(
      solve_kepler_eccentric_anomaly(mean_anomaly, orbit.eccentricity), orbit.eccentricity);
}

// v_body = body_from_ric(t) v_ric.
EGLIDER_HD Mat3 body_from_ric(const BodyRotation& rotation, const HeliocentricOrbit& orbit,
                              double t_s) {
  const double w = rotation.prime_meridian_t0_rad + rotation.rate_rad_s * t_s;
  return rotation_z(w) * rotation.equator_from_ecliptic *
         rotation_z(-ric_frame_angle_rad(orbit, t_s));
}

}  // namespace eglider
