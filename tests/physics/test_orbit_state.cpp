// orbit_state_at (study eqs. 1-3): theta(t) satisfies Kepler's equation, is continuous over
// revolutions, and theta-dot, theta-ddot and d agree with independent closed forms and finite
// differences.
#include <catch2/catch.hpp>

#include <cmath>

#include "kernels/physics/constants.h"
#include "kernels/physics/orbit.h"
#include "tests/physics/physics_test_support.h"

namespace eglider {
namespace {

using constants::kPi;
using test::report;

// Reference eccentric anomaly by bisection on E - e sin E = M (monotonic; |E - M| <= e), written
// independently of the core's Newton solver.
double eccentric_anomaly_bisection(double m, double e) {
  double lo = m - e - 1e-12, hi = m + e + 1e-12;
  for (int i = 0; i < 200 && hi - lo > 0.0; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi)
      break;
    if (mid - e * std::sin(mid) - m > 0.0)
      hi = mid;
    else
      lo = mid;
  }
  return 0.5 * (lo + hi);
}

// E from theta in the same revolution as theta: tan(E/2) = sqrt((1-e)/(1+e)) tan(theta/2) on the
// principal branch, plus the revolutions of theta (theta and E cross every multiple of pi
// together).
double eccentric_from_true_unwrapped(double theta, double e) {
  const double k = std::floor((theta + kPi) / (2.0 * kPi));
  const double principal = theta - 2.0 * kPi * k;  // in [-pi, pi)
  return 2.0 * std::atan2(std::sqrt(1.0 - e) * std::sin(0.5 * principal),
                          std::sqrt(1.0 + e) * std::cos(0.5 * principal)) +
         2.0 * kPi * k;
}

HeliocentricOrbit test_orbit(double e, double m0) {
  const double a = constants::kAstronomicalUnit_m;
  const double mu = constants::kSunGravitationalParameter_m3_s2;
  return {a, e, std::sqrt(mu / (a * a * a)), mu, m0};
}

TEST_CASE("orbit_state_at theta satisfies Kepler's equation over several orbits",
          "[orbit][kepler]") {
  for (double e : {0.1, 0.5, 0.9}) {
    const HeliocentricOrbit orbit = test_orbit(e, 0.7);
    const double period = 2.0 * kPi / orbit.mean_motion_rad_s;
    double worst = 0.0;
    double previous_theta = -1e300;
    const int samples = 20000;
    for (int i = 0; i <= samples; ++i) {
      // t in [-1, 4] periods: before the epoch and across four revolution boundaries.
      const double t = -period + 5.0 * period * i / samples;
      const OrbitState os = orbit_state_at(orbit, t);
      const double ecc = eccentric_from_true_unwrapped(os.true_anomaly_rad, e);
      const double m_from_theta = ecc - e * std::sin(ecc);
      const double m_expected = orbit.mean_anomaly0_rad + orbit.mean_motion_rad_s * t;
      const double err = std::fabs(m_from_theta - m_expected);
      worst = std::fmax(worst, err);
      INFO("e " << e << " t " << t << " theta " << os.true_anomaly_rad);
      // 1e-12 rad: |M| <= 30 rad (ulp 3.6e-15); theta -> M is well conditioned (dM/dtheta =
      // (1-e^2)^1.5/(1+e cos theta)^2 <= 8.3 at aphelion for e = 0.9), so ~1e-14 is expected.
      REQUIRE(err < 1e-12);
      // Continuity: theta increases monotonically through every revolution (no 2 pi jumps).
      REQUIRE(os.true_anomaly_rad > previous_theta);
      previous_theta = os.true_anomaly_rad;
    }
    // One full period later theta has advanced by exactly 2 pi (1e-12 rad, as above).
    for (double t : {0.0, 0.3 * period, 0.5 * period, 0.77 * period}) {
      const double advance = orbit_state_at(orbit, t + period).true_anomaly_rad -
                             orbit_state_at(orbit, t).true_anomaly_rad;
      CHECK(advance == Approx(2.0 * kPi).margin(1e-11));
    }
    report("[orbit] e %.1f: worst |M(theta(t)) - (M0 + n t)| = %.3e rad", e, worst);
  }
}

TEST_CASE("orbit_state_at distance and rates match closed forms in E", "[orbit]") {
  for (double e : {0.0, 0.1, 0.5, 0.9}) {
    const HeliocentricOrbit orbit = test_orbit(e, -0.4);
    const double a = orbit.semi_major_axis_m, n = orbit.mean_motion_rad_s;
    const double period = 2.0 * kPi / n;
    double worst_d = 0.0, worst_rate = 0.0;
    for (int i = 0; i <= 500; ++i) {
      const double t = 2.0 * period * i / 500.0;
      const OrbitState os = orbit_state_at(orbit, t);
      const double ecc = eccentric_anomaly_bisection(orbit.mean_anomaly0_rad + n * t, e);
      // d = a (1 - e cos E) and theta-dot = n sqrt(1-e^2) / (1 - e cos E)^2: standard two-body
      // closed forms in E, independent of the code's p/(1+e cos theta) and h/d^2.
      const double d_ref = a * (1.0 - e * std::cos(ecc));
      const double rate_ref =
          n * std::sqrt(1.0 - e * e) / ((1.0 - e * std::cos(ecc)) * (1.0 - e * std::cos(ecc)));
      // Both follow from theta to rounding: relative 1e-12 covers dtheta ~1e-14 amplified by
      // e sin/(1 + e cos) <= 9 (e = 0.9), and the mean motion / mu consistency n^2 a^3 = mu.
      worst_d = std::fmax(worst_d, std::fabs(os.sun_distance_m / d_ref - 1.0));
      worst_rate = std::fmax(worst_rate, std::fabs(os.true_anomaly_rate_rad_s / rate_ref - 1.0));
      INFO("e " << e << " t " << t);
      REQUIRE(os.sun_distance_m == Approx(d_ref).epsilon(1e-12));
      REQUIRE(os.true_anomaly_rate_rad_s == Approx(rate_ref).epsilon(1e-12));
      // And the conic itself, d = p / (1 + e cos theta), p = a (1 - e^2).
      REQUIRE(os.sun_distance_m ==
              Approx(a * (1.0 - e * e) / (1.0 + e * std::cos(os.true_anomaly_rad))).epsilon(1e-13));
    }
    report("[orbit] e %.1f: worst rel err d %.3e, theta-dot %.3e", e, worst_d, worst_rate);
  }
}

TEST_CASE("orbit_state_at theta-dot and theta-ddot match finite differences", "[orbit]") {
  for (double e : {0.1, 0.5, 0.9}) {
    const HeliocentricOrbit orbit = test_orbit(e, 0.2);
    const double period = 2.0 * kPi / orbit.mean_motion_rad_s;
    double worst_rate = 0.0, worst_accel = 0.0, worst_accel2 = 0.0;
    for (int i = 0; i < 97; ++i) {
      const double t = 1.3 * period * (i + 0.5) / 97.0;
      const OrbitState os = orbit_state_at(orbit, t);
      // Step chosen so theta changes by ~1e-4 rad: the central-difference truncation error is
      // (theta-dot h)^2 / 6 ~ 2e-9 relative times the harmonics of 1/(1+e cos theta) (x30 at
      // e = 0.9: measured 6e-8), and rounding ~ulp(theta)/(theta-dot h) ~ 1e-10.
      const double h = 1e-4 / os.true_anomaly_rate_rad_s;
      const OrbitState plus = orbit_state_at(orbit, t + h), minus = orbit_state_at(orbit, t - h);
      const double rate_fd = (plus.true_anomaly_rad - minus.true_anomaly_rad) / (2.0 * h);
      const double accel_fd =
          (plus.true_anomaly_rate_rad_s - minus.true_anomaly_rate_rad_s) / (2.0 * h);
      const double rate_err = std::fabs(rate_fd / os.true_anomaly_rate_rad_s - 1.0);
      // theta-ddot passes through zero at the apsides: normalise by its amplitude scale
      // 2 e theta-dot^2 / (1 + e cos theta), the factor multiplying sin(theta) in eq. 3.
      const double accel_scale = 2.0 * e * os.true_anomaly_rate_rad_s * os.true_anomaly_rate_rad_s /
                                 (1.0 + e * std::cos(os.true_anomaly_rad));
      const double accel_err = std::fabs(accel_fd - os.true_anomaly_accel_rad_s2) / accel_scale;
      // theta-ddot also from the second difference of theta itself, with a step of ~1e-3 rad:
      // rounding 4 ulp(theta) / (h2^2 * scale) ~ 1e-7 and truncation ~(h2 theta-dot)^2 x the
      // harmonics, ~4e-6 at e = 0.9.
      const double h2 = 1e-3 / os.true_anomaly_rate_rad_s;
      const double second_diff =
          (orbit_state_at(orbit, t + h2).true_anomaly_rad - 2.0 * os.true_anomaly_rad +
           orbit_state_at(orbit, t - h2).true_anomaly_rad) /
          (h2 * h2);
      const double accel_err2 = std::fabs(second_diff - os.true_anomaly_accel_rad_s2) / accel_scale;
      worst_rate = std::fmax(worst_rate, rate_err);
      worst_accel = std::fmax(worst_accel, accel_err);
      worst_accel2 = std::fmax(worst_accel2, accel_err2);
      INFO("e " << e << " t " << t << " theta " << os.true_anomaly_rad);
      // 1e-6: over 10x the measured truncation error at e = 0.9 (where the harmonics are
      // largest); a wrong factor in eq. 2 or 3 (e.g. h^2/d^2, or a missing 2) fails by O(1).
      REQUIRE(rate_err < 1e-6);
      REQUIRE(accel_err < 1e-6);
      // 1e-4 for the second difference (measured 1.1e-7 / 5.1e-7 / 3.7e-6 for e = 0.1 / 0.5 /
      // 0.9).
      REQUIRE(accel_err2 < 1e-4);
    }
    report("[orbit] e %.1f: FD rel err theta-dot %.3e, theta-ddot %.3e (2nd diff of theta %.3e)", e,
           worst_rate, worst_accel, worst_accel2);
  }
}

}  // namespace
}  // namespace eglider
