// The full eccentric relative-motion model (study eq. 7) against (a) Clohessy-Wiltshire for a
// circular orbit and (b) an independent reference: the asteroid and the spacecraft propagated as
// two separate heliocentric Kepler orbits (exact two-body motion through Kepler's equation, in
// extended precision), differenced and rotated into RIC.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "tests/physics/physics_test_support.h"

namespace eglider {
namespace {

using test::report;

// ---- (a) e = 0 reduces to CW -------------------------------------------------------------------

TEST_CASE("Full model with e = 0 equals CW", "[eccentric][cw]") {
  const double a = constants::kAstronomicalUnit_m;
  const DynamicsModel full = test::full_model(a, 0.0, 1.1);  // M0 is irrelevant when e = 0
  DynamicsModel cw = full;
  cw.frame.kind = FrameModelKind::kClohessyWiltshire;
  const double n = full.frame.orbit.mean_motion_rad_s;
  const TranslationalState s0 = make_translational_state({10.0, -5.0, 3.0}, {1e-4, -2e-5, 5e-5});
  const double duration = 5.0 * constants::kSecondsPerDay;
  const TranslationalRhs<NoField> rhs_full{full, {}}, rhs_cw{cw, {}};

  // With e = 0, 2 mu/d^3 + thetadot^2 = 3 N^2 etc. hold to rounding (mu = n^2 a^3 to 1 ulp), so
  // the two right-hand sides agree to ~1e-15 relative; both with the same RK4 steps then agree to
  // accumulated rounding. 1e-12 relative: 430 steps x a few ulps, with margin.
  NullObserver null;
  const auto r_full = propagate(rhs_full, test::rk4_settings(duration, 1000.0), s0, null);
  const auto r_cw = propagate(rhs_cw, test::rk4_settings(duration, 1000.0), s0, null);
  const double scale = norm(position_m(r_cw.final_state));
  const double rk4_diff = test::position_error_m(r_full.final_state, r_cw.final_state) / scale;
  report("[eccentric] e = 0 vs CW, RK4 1000 s over 5 days: rel pos diff %.3e", rk4_diff);
  CHECK(rk4_diff < 1e-12);

  // dopri5 at rtol 1e-12 for each: each is within ~2e-14 of the closed form (see [cw]); 1e-10
  // relative is the brief's target and leaves a wide margin.
  const auto d_full = propagate(rhs_full, test::dopri5_settings(duration, 1e-12, 1e-18), s0, null);
  const auto d_cw = propagate(rhs_cw, test::dopri5_settings(duration, 1e-12, 1e-18), s0, null);
  const double dopri_diff = test::position_error_m(d_full.final_state, d_cw.final_state) / scale;
  const double vel_diff = test::velocity_error_m_s(d_full.final_state, d_cw.final_state) /
                          norm(velocity_m_s(d_cw.final_state));
  report("[eccentric] e = 0 vs CW, dopri5 1e-12 over 5 days: rel pos diff %.3e, vel %.3e",
         dopri_diff, vel_diff);
  CHECK(dopri_diff < 1e-10);
  CHECK(vel_diff < 1e-10);
  // And the CW closed form (physics_refs.md section 5) for the full model directly.
  const double cf_diff =
      test::position_error_m(d_full.final_state, test::cw_closed_form(n, s0, duration)) / scale;
  report("[eccentric] e = 0 full model vs CW closed form: rel pos err %.3e", cf_diff);
  CHECK(cf_diff < 1e-10);
}

// ---- (b) two Kepler orbits in extended precision ------------------------------------------------

using Real = long double;

struct V3 {
  Real x, y, z;
};
V3 operator+(V3 a, V3 b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
V3 operator-(V3 a, V3 b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
V3 operator*(Real s, V3 a) {
  return {s * a.x, s * a.y, s * a.z};
}
Real dot(V3 a, V3 b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
V3 cross(V3 a, V3 b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
Real norm(V3 a) {
  return std::sqrt(dot(a, a));
}

struct Cartesian {
  V3 r, v;
};

// Heliocentric state on the orbit (a, e, M) in the perifocal frame (x to perihelion, z along
// the angular momentum): r = a (cos E - e, sqrt(1-e^2) sin E), v = sqrt(mu a)/r (-sin E,
// sqrt(1-e^2) cos E). E from Newton's method on Kepler's equation, in extended precision.
Cartesian kepler_state(Real mu, Real a, Real e, Real mean_anomaly) {
  Real ecc = mean_anomaly + e * std::sin(mean_anomaly);
  for (int i = 0; i < 60; ++i) {
    const Real step = (ecc - e * std::sin(ecc) - mean_anomaly) / (1 - e * std::cos(ecc));
    ecc -= step;
    if (std::fabs(step) < 1e-19L)
      break;
  }
  const Real q = std::sqrt(1 - e * e);
  const Real r = a * (1 - e * std::cos(ecc));
  const Real speed = std::sqrt(mu * a) / r;
  return {{a * (std::cos(ecc) - e), a * q * std::sin(ecc), 0},
          {-speed * std::sin(ecc), speed * q * std::cos(ecc), 0}};
}

// Two-body propagation by dt with Lagrange's f and g in the eccentric-anomaly difference dE,
// from n dt = dE + (sigma0/sqrt(a)) (1 - cos dE) - (1 - r0/a) sin dE, sigma0 = r0.v0/sqrt(mu)
// (Battin, section 4.4; valid for any elliptic state, no element singularities).
Cartesian propagate_two_body(Real mu, const Cartesian& s0, Real dt) {
  const Real r0 = norm(s0.r);
  const Real a = 1 / (2 / r0 - dot(s0.v, s0.v) / mu);
  const Real sigma0 = dot(s0.r, s0.v) / std::sqrt(mu);
  const Real n = std::sqrt(mu / (a * a * a));
  const Real c1 = sigma0 / std::sqrt(a), c2 = 1 - r0 / a;
  Real de = n * dt;
  for (int i = 0; i < 60; ++i) {
    const Real f = de + c1 * (1 - std::cos(de)) - c2 * std::sin(de) - n * dt;
    const Real fp = 1 + c1 * std::sin(de) - c2 * std::cos(de);
    const Real step = f / fp;
    de -= step;
    if (std::fabs(step) < 1e-19L)
      break;
  }
  const Real r = a + (r0 - a) * std::cos(de) + sigma0 * std::sqrt(a) * std::sin(de);
  const Real f = 1 - a / r0 * (1 - std::cos(de));
  const Real g = dt - (de - std::sin(de)) / n;
  const Real fdot = -std::sqrt(mu * a) * std::sin(de) / (r * r0);
  const Real gdot = 1 - a / r * (1 - std::cos(de));
  return {f * s0.r + g * s0.v, fdot * s0.r + gdot * s0.v};
}

// RIC axes of the asteroid state (x radial from the Sun, z along the angular momentum, y = z x x)
// and the frame rate thetadot = |r x v| / r^2.
struct RicFrame {
  V3 x, y, z;
  Real rate;
};
RicFrame ric_frame(const Cartesian& body) {
  const V3 h = cross(body.r, body.v);
  const Real r = norm(body.r);
  const V3 x = (1 / r) * body.r;
  const V3 z = (1 / norm(h)) * h;
  return {x, cross(z, x), z, norm(h) / (r * r)};
}

// Spacecraft heliocentric state from the asteroid state and the RIC relative state: r = r_b +
// R rho, v = v_b + R (rho' + omega x rho), omega = thetadot z.
Cartesian to_inertial(const Cartesian& body, const TranslationalState& rel) {
  const RicFrame f = ric_frame(body);
  const V3 rho{rel.y[0], rel.y[1], rel.y[2]};
  const V3 rho_dot{rel.y[3], rel.y[4], rel.y[5]};
  const V3 w_cross_rho{-f.rate * rho.y, f.rate * rho.x, 0};
  const V3 vel = rho_dot + w_cross_rho;
  return {body.r + (rho.x * f.x + rho.y * f.y + rho.z * f.z),
          body.v + (vel.x * f.x + vel.y * f.y + vel.z * f.z)};
}

// The inverse: RIC relative state of the spacecraft.
TranslationalState to_ric(const Cartesian& body, const Cartesian& sc) {
  const RicFrame f = ric_frame(body);
  const V3 dr = sc.r - body.r, dv = sc.v - body.v;
  const V3 rho{dot(dr, f.x), dot(dr, f.y), dot(dr, f.z)};
  const V3 rot{dot(dv, f.x), dot(dv, f.y), dot(dv, f.z)};
  const V3 rho_dot{rot.x + f.rate * rho.y, rot.y - f.rate * rho.x, rot.z};
  return {{static_cast<double>(rho.x), static_cast<double>(rho.y), static_cast<double>(rho.z),
           static_cast<double>(rho_dot.x), static_cast<double>(rho_dot.y),
           static_cast<double>(rho_dot.z)}};
}

TEST_CASE("Full eccentric model matches two differenced Kepler orbits", "[eccentric][kepler]") {
  // Extended precision is what makes the differencing honest: heliocentric positions ~5e10 m
  // carry 5e10 * 2^-64 = 3e-9 m of rounding in long double, against 5e-6 m in double.
  if (std::numeric_limits<Real>::digits < 64) {
    WARN("long double has no extended precision here: two-body reference skipped");
    return;
  }
  const double a = 0.3 * constants::kAstronomicalUnit_m;  // n = 1.2e-6 rad/s: 1.05 rad in 10 days
  const double mu = constants::kSunGravitationalParameter_m3_s2;
  const double duration = 10.0 * constants::kSecondsPerDay;
  // M0 = -0.5 rad: the ten days run through perihelion, where thetaddot changes sign.
  const double m0 = -0.5;
  const TranslationalState rel0 =
      make_translational_state({60.0, -70.0, 40.0}, {2e-5, 1e-5, -3e-5});  // |rho| = 100 m

  for (double e : {0.0, 0.3, 0.6}) {
    const DynamicsModel model = test::full_model(a, e, m0);
    const TranslationalRhs<NoField> rhs{model, {}};
    test::RecordingObserver obs;
    const auto result = propagate(rhs, test::dopri5_settings(duration, 1e-12, 1e-18), rel0, obs);
    REQUIRE(result.outcome == Outcome::kCompleted);

    // Reference: the asteroid on its orbit with its own consistent mean motion sqrt(mu/a^3)
    // (the model's double n differs by <= 1 ulp, a frame rotation of ~1e-16 rad), the spacecraft
    // from the exact inertial state at t = 0 propagated as its own two-body orbit.
    const Real mu_l = mu, a_l = a, e_l = e;
    const Real n_l = std::sqrt(mu_l / (a_l * a_l * a_l));
    const Cartesian body0 = kepler_state(mu_l, a_l, e_l, m0);
    const Cartesian sc0 = to_inertial(body0, rel0);
    double worst_pos = 0.0, worst_vel = 0.0;
    for (size_t i = 0; i < obs.t.size(); ++i) {
      const Real t = obs.t[i];
      const Cartesian body = kepler_state(mu_l, a_l, e_l, m0 + n_l * t);
      const TranslationalState ref = to_ric(body, propagate_two_body(mu_l, sc0, t));
      worst_pos =
          std::fmax(worst_pos, test::position_error_m(obs.s[i], ref) / norm(position_m(ref)));
      worst_vel =
          std::fmax(worst_vel, test::velocity_error_m_s(obs.s[i], ref) / norm(velocity_m_s(ref)));
    }
    const TranslationalState ref_end =
        to_ric(kepler_state(mu_l, a_l, e_l, m0 + n_l * duration),
               propagate_two_body(mu_l, sc0, static_cast<Real>(duration)));
    report(
        "[eccentric] e %.1f: final rho (%.6f, %.6f, %.6f) m; max rel err pos %.3e, vel %.3e "
        "over %zu steps",
        e, ref_end.y[0], ref_end.y[1], ref_end.y[2], worst_pos, worst_vel, obs.t.size());
    INFO("e " << e << " max relative position error " << worst_pos << " velocity " << worst_vel);
    // Eq. 7 linearises the Sun's gravity in rho/d: the neglected term is ~(3/2) rho/d ~ 1e-8
    // relative at perihelion (d = 0.3 AU (1 - e)). Measured 1.3e-9 / 3.8e-9 / 6.6e-9 (position)
    // and 3.3e-9 / 7.4e-9 / 8.9e-9 (velocity) for e = 0, 0.3, 0.6; a 10 m offset shrinks them
    // ~8x, to the 5e-10 floor of the extended-precision reference, which confirms the residual
    // is the linearisation. 5e-8 keeps a 5x margin; a wrong sign or factor in any term of
    // eq. 7 (each 1e-2 .. 1 of the motion over ten days) fails by orders of magnitude.
    CHECK(worst_pos < 5e-8);
    CHECK(worst_vel < 5e-8);
  }
}

}  // namespace
}  // namespace eglider
