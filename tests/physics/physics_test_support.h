#pragma once
// Shared helpers for the physics-core tests: model and settings builders, a closed-form
// Clohessy-Wiltshire reference, and an opt-in report of measured errors.
//
// Every reference number used by a test is copied into its source with a citation; nothing is
// read from disk at run time. Set EGLIDER_PHYSICS_VERBOSE=1 to print the measured errors.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "kernels/fields/analytic_fields.h"
#include "kernels/physics/constants.h"
#include "kernels/physics/dynamics.h"
#include "kernels/physics/state.h"
#include "kernels/propagate.h"

namespace eglider::test {

inline bool verbose() {
  static const bool on = [] {
    const char* v = std::getenv("EGLIDER_PHYSICS_VERBOSE");
    return v != nullptr && v[0] != '\0' && v[0] != '0';
  }();
  return on;
}

// printf-style report of a measured quantity, shown only when EGLIDER_PHYSICS_VERBOSE is set.
template <class... Args>
void report(const char* format, Args... args) {
  if (!verbose())
    return;
  std::printf(format, args...);
  std::printf("\n");
  std::fflush(stdout);
}

// physics_refs.md table "Derived reference numbers": N = sqrt(GM_sun / AU^3).
constexpr double kMeanMotion1Au = 1.990983674588946e-7;

// A model with every force off: CW frame with mean motion n (n = 0 removes the frame terms too).
inline DynamicsModel cw_model(double n, double mu = 0.0) {
  DynamicsModel model{};
  const double a = constants::kAstronomicalUnit_m;
  model.frame = {FrameModelKind::kClohessyWiltshire, {a, 0.0, n, n * n * a * a * a, 0.0}};
  model.gravity = {GravityModelKind::kPointMass, mu, {}};
  model.srp = {false, 0.0, ShadowModelKind::kNone, 0.0};
  model.charge_to_mass_C_kg = 0.0;
  return model;
}

// Full eccentric frame about a Kepler orbit of semi-major axis a and eccentricity e (mu_sun =
// GM_sun, n from Kepler's third law); no forces.
inline DynamicsModel full_model(double a_m, double e, double mean_anomaly0_rad) {
  DynamicsModel model{};
  const double mu_sun = constants::kSunGravitationalParameter_m3_s2;
  const double n = std::sqrt(mu_sun / (a_m * a_m * a_m));
  model.frame = {FrameModelKind::kFullEccentric, {a_m, e, n, mu_sun, mean_anomaly0_rad}};
  model.gravity = {GravityModelKind::kPointMass, 0.0, {}};
  model.srp = {false, 0.0, ShadowModelKind::kNone, 0.0};
  model.charge_to_mass_C_kg = 0.0;
  return model;
}

// No impact (radius 0), no escape (1e30 m), event tolerance 1e-6 s.
inline EventSettings no_events() {
  return {0.0, 1e30, 1e-6};
}

inline PropagationSettings dopri5_settings(double duration_s, double rtol, double atol,
                                           EventSettings events = no_events()) {
  return {
      IntegratorKind::kDopri5, 10.0, duration_s, rtol, atol, 1e-9, duration_s, 100000000LL, events};
}

inline PropagationSettings rk4_settings(double duration_s, double step_s,
                                        EventSettings events = no_events()) {
  return {IntegratorKind::kRk4, step_s, duration_s, 0.0, 0.0, 0.0, 0.0, 100000000LL, events};
}

// Records every (t, state) the propagator reports.
struct RecordingObserver {
  std::vector<double> t;
  std::vector<TranslationalState> s;
  void operator()(double ts, const TranslationalState& state) {
    t.push_back(ts);
    s.push_back(state);
  }
};

// Closed-form solution of x'' - 2N y' - 3N^2 x = 0, y'' + 2N x' = 0, z'' + N^2 z = 0
// (physics_refs.md section 5, verified there by a sympy residual of 0).
inline TranslationalState cw_closed_form(double n, const TranslationalState& s0, double t) {
  const double x0 = s0.y[0], y0 = s0.y[1], z0 = s0.y[2];
  const double u0 = s0.y[3], v0 = s0.y[4], w0 = s0.y[5];
  const double c = std::cos(n * t), s = std::sin(n * t), nt = n * t;
  TranslationalState out;
  out.y[0] = (4.0 - 3.0 * c) * x0 + (s / n) * u0 + (2.0 / n) * (1.0 - c) * v0;
  out.y[1] =
      6.0 * (s - nt) * x0 + y0 - (2.0 / n) * (1.0 - c) * u0 + ((4.0 * s - 3.0 * nt) / n) * v0;
  out.y[2] = c * z0 + (s / n) * w0;
  out.y[3] = 3.0 * n * s * x0 + c * u0 + 2.0 * s * v0;
  out.y[4] = -6.0 * n * (1.0 - c) * x0 - 2.0 * s * u0 + (4.0 * c - 3.0) * v0;
  out.y[5] = -n * s * z0 + c * w0;
  return out;
}

inline double position_error_m(const TranslationalState& a, const TranslationalState& b) {
  return norm(position_m(a) - position_m(b));
}
inline double velocity_error_m_s(const TranslationalState& a, const TranslationalState& b) {
  return norm(velocity_m_s(a) - velocity_m_s(b));
}

}  // namespace eglider::test
