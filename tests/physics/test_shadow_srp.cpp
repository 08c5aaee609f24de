// Shadow functions of the main body (physics_refs.md section 3 table: R_b = 14 m, Sun at -1 AU
// along x) and the cannonball SRP acceleration: 1/d^2 scaling, anti-sunward direction, shadow.
#include <catch2/catch.hpp>

#include <cmath>

#include "kernels/physics/srp.h"
#include "tests/physics/physics_test_support.h"

namespace eglider {
namespace {

using constants::kAstronomicalUnit_m;
using constants::kPi;
using test::report;

constexpr double kBodyRadius = 14.0;

TEST_CASE("Conical shadow matches the physics_refs table", "[shadow][srp]") {
  // physics_refs.md section 3, conical model (Montenbruck & Gill 3.4), printed to 8 decimals.
  const struct {
    Vec3 r;
    double nu;
  } table[] = {{{100, 0, 0}, 0.0},           {{100, 13.6, 0}, 0.03113453},
               {{100, 14.0, 0}, 0.50354751}, {{100, 14.3, 0}, 0.88157467},
               {{100, 14.6, 0}, 1.0},        {{1000, 10, 0}, 0.03672944},
               {{3100, 0, 0}, 0.05693996},   {{5000, 0, 0}, 0.63748923}};
  double worst = 0.0;
  for (const auto& row : table) {
    const double nu =
        conical_shadow_factor(row.r, sun_direction_ric(), kAstronomicalUnit_m, kBodyRadius);
    worst = std::fmax(worst, std::fabs(nu - row.nu));
    INFO("r (" << row.r.x << ", " << row.r.y << ", " << row.r.z << ") nu " << nu);
    // 1e-6 absolute: the table's 8 decimals carry 5e-9 rounding; the remaining margin covers
    // the conditioning of acos near 1 for the small separations (c ~ 1e-2 rad).
    CHECK(nu == Approx(row.nu).margin(1e-6));
    // The same through the model dispatch.
    const SrpModel srp{true, 1.0, ShadowModelKind::kConical, kBodyRadius};
    CHECK(shadow_factor(srp, row.r, kAstronomicalUnit_m) == Approx(row.nu).margin(1e-6));
  }
  report("[shadow] conical vs physics_refs table: worst |dnu| %.3e", worst);
  // The same table mirrored in y and rotated about x (the shadow is axially symmetric).
  for (const auto& row : table) {
    const Vec3 rotated{row.r.x, -0.6 * row.r.y, 0.8 * row.r.y};
    CHECK(conical_shadow_factor(rotated, sun_direction_ric(), kAstronomicalUnit_m, kBodyRadius) ==
          Approx(row.nu).margin(1e-6));
  }
}

// Independent check of the disc-overlap geometry: the visible fraction of a solar disc of angular
// radius a behind an occulting disc of radius b at separation c, by 1-D quadrature of the arc of
// each ring of the solar disc that falls inside the occulter.
double visible_fraction_quadrature(double a, double b, double c) {
  const int rings = 200000;
  double covered = 0.0;
  for (int i = 0; i < rings; ++i) {
    const double rho = a * (i + 0.5) / rings;
    double half_arc;
    if (c == 0.0) {
      half_arc = rho < b ? kPi : 0.0;
    } else {
      const double cos_psi = (rho * rho + c * c - b * b) / (2.0 * rho * c);
      half_arc = cos_psi >= 1.0 ? 0.0 : (cos_psi <= -1.0 ? kPi : std::acos(cos_psi));
    }
    covered += 2.0 * half_arc * rho * (a / rings);
  }
  return 1.0 - covered / (kPi * a * a);
}

TEST_CASE("Conical shadow overlap area agrees with direct quadrature", "[shadow][srp]") {
  // Off-axis points throughout (c > 0): exactly on the axis the ring integrand is a step at
  // rho = b, which the midpoint rule resolves only to 1/rings; the annular on-axis cases are in
  // the table test above. At 3100 m, a - b = 1.34e-4 rad: (3100, 0.3, 0) is annular (c = 9.7e-5
  // < a - b, the 1 - b^2/a^2 branch), (3100, 0.5, 0) just partial (c = 1.6e-4).
  const Vec3 points[] = {{100, 13.6, 0}, {100, 14.0, 0}, {100, 14.3, 0},
                         {1000, 10, 0},  {2000, 3, 4},   {3100, 0.3, 0},
                         {3100, 0.5, 0}, {5000, 1, 0},   {4000, 5, 0}};
  const Vec3 sun = sun_direction_ric();
  for (const Vec3& r : points) {
    const Vec3 to_sun = kAstronomicalUnit_m * sun - r;
    const double a = std::asin(constants::kSunRadius_m / norm(to_sun));
    const double b = std::asin(kBodyRadius / norm(r));
    const double c = std::acos(std::fmin(1.0, -dot(r, to_sun) / (norm(r) * norm(to_sun))));
    const double ref = visible_fraction_quadrature(a, b, c);
    const double nu = conical_shadow_factor(r, sun, kAstronomicalUnit_m, kBodyRadius);
    report("[shadow] r (%.0f, %.1f, %.0f): conical %.8f, quadrature %.8f, diff %.2e", r.x, r.y, r.z,
           nu, ref, nu - ref);
    INFO("r (" << r.x << ", " << r.y << ", " << r.z << ") quadrature " << ref << " model " << nu);
    // Midpoint rule over 2e5 rings: the integrand has square-root edges, error ~(1/2e5)^1.5 ~
    // 1e-8. Tolerance 1e-6 absolute.
    CHECK(nu == Approx(ref).margin(1e-6));
  }
}

TEST_CASE("Cylindrical shadow in and out cases", "[shadow][srp]") {
  const Vec3 sun = sun_direction_ric();
  // Inside the infinite cylinder |lateral| < R_b behind the body (x > 0): 0.
  for (const Vec3 r : {Vec3{100, 0, 0}, Vec3{100, 13.9, 0}, Vec3{20, 0, -13.9}, Vec3{5000, 7, 7},
                       Vec3{15, 9.8, 9.8}})
    CHECK(cylindrical_shadow_factor(r, sun, kBodyRadius) == 0.0);
  // Outside it, or on the sunlit side: 1.
  for (const Vec3 r : {Vec3{100, 14.1, 0}, Vec3{100, 0, -14.1}, Vec3{5000, 10, 10},
                       Vec3{-100, 0, 0}, Vec3{-15, 1, 1}, Vec3{0, 20, 0}})
    CHECK(cylindrical_shadow_factor(r, sun, kBodyRadius) == 1.0);
}

TEST_CASE("Sunlit side is never shadowed", "[shadow][srp]") {
  // Points with x <= -1 m (Sun side) outside the body, over a spiral of directions and radii
  // 14.01 m .. 10 km. For |r| < 215 m the body's limb is > asin(1/|r|) > a_sun = 4.65e-3 rad away
  // from the Sun's disc, and beyond that b < 0.066 rad << 90 deg: full sunlight in both models.
  int checked = 0;
  for (int i = 0; i < 2000; ++i) {
    const double u = (i + 0.5) / 2000.0;
    const double radius = 14.01 * std::pow(10000.0 / 14.01, std::fmod(7.31 * u, 1.0));
    const double cos_polar = -u;  // x / |r| in (-1, 0)
    const double sin_polar = std::sqrt(1.0 - cos_polar * cos_polar);
    const double azimuth = 2.399963 * i;  // golden angle
    const Vec3 r =
        radius * Vec3{cos_polar, sin_polar * std::cos(azimuth), sin_polar * std::sin(azimuth)};
    if (r.x > -1.0)
      continue;
    ++checked;
    INFO("r (" << r.x << ", " << r.y << ", " << r.z << ")");
    REQUIRE(cylindrical_shadow_factor(r, sun_direction_ric(), kBodyRadius) == 1.0);
    REQUIRE(conical_shadow_factor(r, sun_direction_ric(), kAstronomicalUnit_m, kBodyRadius) == 1.0);
  }
  CHECK(checked > 1900);
}

TEST_CASE("SRP acceleration scales as 1/d^2 and points anti-sunward", "[srp]") {
  const double a1 = 5.4e-8;
  const SrpModel srp{true, a1, ShadowModelKind::kNone, kBodyRadius};
  const Vec3 r{-40.0, 3.0, 2.0};
  const Vec3 at1 = srp_acceleration(srp, r, kAstronomicalUnit_m);
  const Vec3 at2 = srp_acceleration(srp, r, 2.0 * kAstronomicalUnit_m);
  const Vec3 at_half = srp_acceleration(srp, r, 0.5 * kAstronomicalUnit_m);
  // Flux 1361 (1 AU/d)^2 (physics-notes.md): exact powers of two, so 1e-15 relative.
  CHECK(at1.x == Approx(a1).epsilon(1e-15));
  CHECK(at2.x == Approx(a1 / 4.0).epsilon(1e-15));
  CHECK(at_half.x == Approx(4.0 * a1).epsilon(1e-15));
  // Sunlight travels along +x in RIC (the Sun is at -x): the push is +x only.
  for (const Vec3& a : {at1, at2, at_half}) {
    CHECK(a.x > 0.0);
    CHECK(a.y == 0.0);
    CHECK(a.z == 0.0);
  }
  // Disabled: zero.
  const SrpModel off{false, a1, ShadowModelKind::kNone, kBodyRadius};
  CHECK(norm(srp_acceleration(off, r, kAstronomicalUnit_m)) == 0.0);
  // Shadow factors multiply the magnitude.
  const SrpModel cyl{true, a1, ShadowModelKind::kCylindrical, kBodyRadius};
  const SrpModel con{true, a1, ShadowModelKind::kConical, kBodyRadius};
  CHECK(norm(srp_acceleration(cyl, {100, 0, 0}, kAstronomicalUnit_m)) == 0.0);
  CHECK(srp_acceleration(con, {1000, 10, 0}, kAstronomicalUnit_m).x ==
        Approx(0.03672944 * a1).epsilon(1e-6));  // physics_refs.md section 3 table
  CHECK(srp_acceleration(cyl, {-100, 0, 0}, kAstronomicalUnit_m).x == Approx(a1).epsilon(1e-15));
}

TEST_CASE("SRP in the dynamics uses the Sun distance of the frame model", "[srp][eccentric]") {
  const double a1 = 5.4e-8;
  const Vec3 r{-40.0, 0.0, 0.0};
  // CW: the semi-major axis (1.5 AU here), so (1/1.5)^2.
  DynamicsModel cw = test::cw_model(test::kMeanMotion1Au);
  cw.frame.orbit.semi_major_axis_m = 1.5 * kAstronomicalUnit_m;
  cw.srp = {true, a1, ShadowModelKind::kNone, kBodyRadius};
  CHECK(force_acceleration_m_s2(cw, NoField{}, 1e6, r).x == Approx(a1 / 2.25).epsilon(1e-14));
  // Full eccentric model at perihelion (M0 = 0, t = 0): d = a (1 - e) = 0.5 AU, so 4 a1; half a
  // period later, aphelion d = 1.5 AU.
  DynamicsModel full = test::full_model(kAstronomicalUnit_m, 0.5, 0.0);
  full.srp = cw.srp;
  CHECK(force_acceleration_m_s2(full, NoField{}, 0.0, r).x == Approx(4.0 * a1).epsilon(1e-14));
  const double half_period = kPi / full.frame.orbit.mean_motion_rad_s;
  CHECK(force_acceleration_m_s2(full, NoField{}, half_period, r).x ==
        Approx(a1 / 2.25).epsilon(1e-12));
}

}  // namespace
}  // namespace eglider
