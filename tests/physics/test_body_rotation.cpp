// The rotating body (kernels/physics/body_rotation.h): a body-fixed point on the equator returns
// to its inertial place after one rotation period (seen in RIC, the frame has turned by the
// orbit's angle meanwhile); with the spin axis on the ecliptic pole it returns in RIC after the
// synodic period; and the gravity of a rotating J2 body seen from RIC equals the closed-form J2
// acceleration about the spin axis rotated into RIC by hand (explicit trigonometry, not the
// kernel's matrices).
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "kernels/physics/body_rotation.h"
#include "kernels/physics/gravity.h"
#include "tests/physics/physics_test_support.h"

namespace eglider {
namespace {

using test::report;

constexpr double kDeg = constants::kPi / 180.0;
constexpr double kDay = constants::kSecondsPerDay;
const double kEps = 84381.448 / 3600.0 * kDeg;  // J2000 obliquity (IAU 1976), 84381.448 arcsec

HeliocentricOrbit orbit_1au(double period_days, double mean_anomaly0_rad = 0.0) {
  const double n = 2.0 * constants::kPi / (period_days * kDay);
  const double a = constants::kAstronomicalUnit_m;
  return {a, 0.0, n, n * n * a * a * a, mean_anomaly0_rad};
}

// v_ric = R_z(theta) v_ecliptic, written out.
Vec3 ric_from_ecliptic(double theta, Vec3 v) {
  return {v.x * std::cos(theta) + v.y * std::sin(theta),
          -v.x * std::sin(theta) + v.y * std::cos(theta), v.z};
}

TEST_CASE("A body-fixed equator point returns after one rotation period", "[rotation]") {
  const HeliocentricOrbit orbit = orbit_1au(365.25, 0.3);
  const double rate_deg_day = 1.0;  // study Table 2
  const BodyRotation rot = make_body_rotation(30.0, 60.0, 15.0, rate_deg_day, 0.0);
  const Vec3 equator{14.0, 0.0, 0.0};
  const double period_s = 360.0 / rate_deg_day * kDay;
  const Vec3 at0 = transpose_times(body_from_ric(rot, orbit, 0.0), equator);
  const Vec3 at_period = transpose_times(body_from_ric(rot, orbit, period_s), equator);
  const Vec3 at_half = transpose_times(body_from_ric(rot, orbit, 0.5 * period_s), equator);
  // The RIC frame turned by N P about +z: undo it (R_z(N P) maps the t = 0 RIC to the later one).
  const double turned = orbit.mean_motion_rad_s * period_s;
  const Vec3 expected = ric_from_ecliptic(turned, at0);
  const double error = norm(at_period - expected) / norm(equator);
  report("equator point after one period: |dr|/R %.2e (RIC frame turned %.3f deg)", error,
         turned / kDeg);
  CHECK(error < 1e-12);
  CHECK(norm(at_half - ric_from_ecliptic(0.5 * turned, at0)) > 1.0);  // half a turn: elsewhere
  CHECK(norm(at_period - at0) > 1.0);                                 // the RIC frame did turn
}

TEST_CASE(
    "With the spin axis on the ecliptic pole, a point returns in RIC after the synodic "
    "period",
    "[rotation]") {
  const HeliocentricOrbit orbit = orbit_1au(365.25);
  // The ecliptic north pole in ICRF: RA 270 deg, Dec 90 deg - obliquity.
  const BodyRotation rot = make_body_rotation(270.0, 90.0 - kEps / kDeg, 0.0, 24.0, 0.0);
  const double spin = 24.0 * kDeg / kDay;  // rad/s
  const double synodic_s = 2.0 * constants::kPi / (spin - orbit.mean_motion_rad_s);
  const Vec3 point{0.0, 14.0, 3.0};
  const Vec3 at0 = transpose_times(body_from_ric(rot, orbit, 0.0), point);
  const Vec3 later = transpose_times(body_from_ric(rot, orbit, synodic_s), point);
  const double error = norm(later - at0) / norm(point);
  report("synodic return: |dr|/|r| %.2e after %.6f days", error, synodic_s / kDay);
  CHECK(error < 1e-12);
}

// -(3/2) J2 mu R^2 / r^4 [(1 - 5 (p.r_hat)^2) r_hat + 2 (p.r_hat) p] plus the point mass, for a
// symmetry axis p (unit vector).
Vec3 j2_about_axis(double mu, double radius, double j2, Vec3 p, Vec3 r) {
  const double rn = norm(r);
  const Vec3 rh = (1.0 / rn) * r;
  const double c = dot(p, rh);
  const double k = -1.5 * j2 * mu * radius * radius / (rn * rn * rn * rn);
  return point_mass_acceleration(mu, r) + k * ((1.0 - 5.0 * c * c) * rh + 2.0 * c * p);
}

TEST_CASE("A rotating J2 body seen from RIC matches the hand-rotated closed form", "[rotation]") {
  const double mu = 0.0017, radius = 14.0, j2 = 0.05 * std::sqrt(5.0);
  std::vector<double> c(harmonic_index(3, 0), 0.0), s(c.size(), 0.0);
  c[0] = 1.0;
  c[harmonic_index(2, 0)] = -j2 / std::sqrt(5.0);
  const double ra = 40.0, dec = 55.0;
  GravityModel gravity{GravityModelKind::kSphericalHarmonics,
                       mu,
                       {mu, radius, 2, c.data(), s.data()},
                       make_body_rotation(ra, dec, 10.0, 1.0, 0.0)};
  FrameModel frame{FrameModelKind::kClohessyWiltshire, orbit_1au(365.25, 0.2)};
  // The pole in ICRF, then the ecliptic (R_x(eps)), then RIC at theta(t).
  const Vec3 pole_icrf{std::cos(dec * kDeg) * std::cos(ra * kDeg),
                       std::cos(dec * kDeg) * std::sin(ra * kDeg), std::sin(dec * kDeg)};
  const Vec3 pole_ecl{pole_icrf.x, pole_icrf.y * std::cos(kEps) + pole_icrf.z * std::sin(kEps),
                      -pole_icrf.y * std::sin(kEps) + pole_icrf.z * std::cos(kEps)};
  double worst = 0.0;
  for (const double t_days : {0.0, 17.0, 91.3, 200.0}) {
    const double t = t_days * kDay;
    const double theta = frame.orbit.mean_anomaly0_rad + frame.orbit.mean_motion_rad_s * t;
    const Vec3 pole = ric_from_ecliptic(theta, pole_ecl);
    for (const Vec3 r : {Vec3{-42, 0, 0}, Vec3{10, 20, -15}, Vec3{0, 0, 25}}) {
      const Vec3 a = SphericalHarmonicsGravity::acceleration(gravity, frame, t, r);
      worst = std::fmax(worst, norm(a - j2_about_axis(mu, radius, j2, pole, r)) /
                                   norm(point_mass_acceleration(mu, r)));
    }
  }
  report("rotating J2 from RIC vs hand-rotated closed form: max |da|/|a| %.2e", worst);
  CHECK(worst < 1e-13);
  // The J2 term matters here: the point mass alone is far off.
  const Vec3 r{10, 20, -15};
  CHECK(norm(SphericalHarmonicsGravity::acceleration(gravity, frame, 0.0, r) -
             point_mass_acceleration(mu, r)) > 1e-3 * norm(point_mass_acceleration(mu, r)));
}

}  // namespace
}  // namespace eglider
