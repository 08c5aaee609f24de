#pragma once
// The main body's heliocentric orbit and the RIC frame it defines (study eqs. 1-3, 7, 9).
// RIC: +x radial away from the Sun, +y along-track, +z along the orbital angular momentum.
#include <cmath>

#include "kernels/physics/constants.h"
#include "kernels/physics/hd.h"
#include "kernels/physics/vec3.h"

namespace eglider {

enum class FrameModelKind : int { kClohessyWiltshire = 0, kFullEccentric = 1 };

struct HeliocentricOrbit {
  double semi_major_axis_m;
  double eccentricity;
  double mean_motion_rad_s;
  // mu consistent with the mean motion (n^2 a^3): equals GM_sun unless the period was given.
  double sun_mu_m3_s2;
  double mean_anomaly0_rad;
};

// Kepler's third law: n = sqrt(mu / a^3).
EGLIDER_HD double kepler_mean_motion_rad_s(double mu_m3_s2, double semi_major_axis_m) {
  const double a = semi_major_axis_m;
  return std::sqrt(mu_m3_s2 / (a * a * a));
}

struct FrameModel {
  FrameModelKind kind;
  HeliocentricOrbit orbit;
};

struct OrbitState {
  double true_anomaly_rad;
  double sun_distance_m;
  double true_anomaly_rate_rad_s;    // thetadot, eq. 2 (h / d^2)
  double true_anomaly_accel_rad_s2;  // thetaddot, eq. 3
};

// Solves Kepler's equation M = E - e sin E for E (elliptic, 0 <= e < 1) by Newton's method from
// a starting guess that converges for every e < 1 (Danby's E0 = M + 0.85 e sign(sin M)).
EGLIDER_HD double solve_kepler_eccentric_anomaly(double mean_anomaly_rad, double e) {
  const double two_pi = 2.0 * constants::kPi;
  double m = std::fmod(mean_anomaly_rad, two_pi);
  if (m > constants::kPi)
    m -= two_pi;
  if (m < -constants::kPi)
    m += two_pi;
  double ecc_anomaly = m + 0.85 * e * (std::sin(m) >= 0.0 ? 1.0 : -1.0);
  for (int iteration = 0; iteration < 50; ++iteration) {
    const double f = ecc_anomaly - e * std::sin(ecc_anomaly) - m;
    const double step = f / (1.0 - e * std::cos(ecc_anomaly));
    ecc_anomaly -= step;
    if (std::fabs(step) < 1e-15 * (1.0 + std::fabs(ecc_anomaly)))
      break;
  }
  // Restore the full revolutions removed above so theta(t) stays continuous.
  return ecc_anomaly + (mean_anomaly_rad - m);
}

EGLIDER_HD double true_from_eccentric_anomaly(double ecc_anomaly_rad, double e) {
  const double half = 0.5 * ecc_anomaly_rad;
  const double revolutions = std::floor((half + 0.5 * constants::kPi) / constants::kPi);
  const double wrapped = half - revolutions * constants::kPi;
  return 2.0 * (std::atan2(std::sqrt(1.0 + e) * std::sin(wrapped),
                           std::sqrt(1.0 - e) * std::cos(wrapped)) +
                revolutions * constants::kPi);
}

EGLIDER_HD double mean_from_true_anomaly(double true_anomaly_rad, double e) {
  const double ecc_anomaly =
      2.0 * std::atan2(std::sqrt(1.0 - e) * std::sin(0.5 * true_anomaly_rad),
                       std::sqrt(1.0 + e) * std::cos(0.5 * true_anomaly_rad));
  return ecc_anomaly - e * std::sin(ecc_anomaly);
}

EGLIDER_HD OrbitState orbit_state_at(const HeliocentricOrbit& orbit, double t_s) {
  const double e = orbit.eccentricity;
  const double mean_anomaly = orbit.mean_anomaly0_rad + orbit.mean_motion_rad_s * t_s;
  const double theta =
      e == 0.0 ? mean_anomaly
               : true_from_eccentric_anomaly(solve_kepler_eccentric_anomaly(mean_anomaly, e), e);
  const double semi_latus_m = orbit.semi_major_axis_m * (1.0 - e * e);
  const double one_plus_ecos = 1.0 + e * std::cos(theta);
  const double d = semi_latus_m / one_plus_ecos;
  const double theta_dot = std::sqrt(semi_latus_m * orbit.sun_mu_m3_s2) / (d * d);
  const double theta_ddot = -2.0 * e * theta_dot * theta_dot * std::sin(theta) / one_plus_ecos;
  return {theta, d, theta_dot, theta_ddot};
}

// Sun distance that sets the SRP flux: constant (the semi-major axis) under Clohessy-Wiltshire.
EGLIDER_HD double sun_distance_m(const FrameModel& frame, double t_s) {
  if (frame.kind == FrameModelKind::kClohessyWiltshire)
    return frame.orbit.semi_major_axis_m;
  return orbit_state_at(frame.orbit, t_s).sun_distance_m;
}

// Frame (tidal, centrifugal, Euler and Coriolis) acceleration in RIC, per unit mass.
EGLIDER_HD Vec3 frame_acceleration(const FrameModel& frame, double t_s, Vec3 r, Vec3 v) {
  if (frame.kind == FrameModelKind::kClohessyWiltshire) {
    const double n = frame.orbit.mean_motion_rad_s;
    return {2.0 * n * v.y + 3.0 * n * n * r.x, -2.0 * n * v.x, -n * n * r.z};
  }
  const OrbitState os = orbit_state_at(frame.orbit, t_s);
  const double tidal =
      frame.orbit.sun_mu_m3_s2 / (os.sun_distance_m * os.sun_distance_m * os.sun_distance_m);
  const double w = os.true_anomaly_rate_rad_s;
  const double wdot = os.true_anomaly_accel_rad_s2;
  return {2.0 * tidal * r.x + wdot * r.y + w * w * r.x + 2.0 * w * v.y,
          -tidal * r.y - wdot * r.x + w * w * r.y - 2.0 * w * v.x, -tidal * r.z};
}

}  // namespace eglider
