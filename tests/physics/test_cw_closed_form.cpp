// Clohessy-Wiltshire dynamics (study eq. 9) against the closed-form solution of physics_refs.md
// section 5: accuracy of dopri5 versus rtol, and the fourth-order convergence of RK4.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "tests/physics/physics_test_support.h"

namespace eglider {
namespace {

using test::cw_closed_form;
using test::kMeanMotion1Au;
using test::report;

constexpr double kTenDays = 864000.0;

// physics_refs.md section 5 test case.
TranslationalState cw_initial_state() {
  return make_translational_state({10.0, -5.0, 3.0}, {1e-4, -2e-5, 5e-5});
}

double relative_position_error(const TranslationalState& num, const TranslationalState& ref) {
  return test::position_error_m(num, ref) / norm(position_m(ref));
}

TEST_CASE("CW closed form reproduces the published test values", "[cw]") {
  const TranslationalState s0 = cw_initial_state();
  // physics_refs.md section 5: state at t = 86400 s and position at t = 864000 s, printed to 16-17
  // significant digits; 1e-13 relative allows a few ulps of rounding in the closed form.
  const TranslationalState day1 = cw_closed_form(kMeanMotion1Au, s0, 86400.0);
  const double ref_day1[6] = {18.614287972408906,   -6.876332486464088,     7.319343088995405,
                              9.939989695863909e-5, -2.3430181344254813e-5, 4.998232815449379e-5};
  for (int j = 0; j < 6; ++j)
    CHECK(day1.y[j] == Approx(ref_day1[j]).epsilon(1e-13));
  const TranslationalState day10 = cw_closed_form(kMeanMotion1Au, s0, kTenDays);
  const double ref_day10[3] = {93.45209140148611, -36.816440382779575, 45.942980734495734};
  for (int j = 0; j < 3; ++j)
    CHECK(day10.y[j] == Approx(ref_day10[j]).epsilon(1e-13));
}

// Runs dopri5 over ten days and returns the largest position error relative to |r(t)| over all
// accepted step ends (the closed form evaluated at each reported time).
double dopri5_max_relative_error(double rtol, long long* steps = nullptr) {
  const TranslationalState s0 = cw_initial_state();
  const TranslationalRhs<NoField> rhs{test::cw_model(kMeanMotion1Au), {}};
  // atol 1e-6 rtol: negligible against rtol |y| for positions (~10-100 m) and velocities
  // (~1e-4 m/s), so the control is effectively relative.
  const PropagationSettings ps = test::dopri5_settings(kTenDays, rtol, 1e-6 * rtol);
  test::RecordingObserver obs;
  const auto result = propagate(rhs, ps, s0, obs);
  REQUIRE(result.outcome == Outcome::kCompleted);
  REQUIRE(result.t_final_s == kTenDays);
  double worst = 0.0;
  for (size_t i = 0; i < obs.t.size(); ++i)
    worst = std::fmax(
        worst, relative_position_error(obs.s[i], cw_closed_form(kMeanMotion1Au, s0, obs.t[i])));
  const double final_err =
      relative_position_error(result.final_state, cw_closed_form(kMeanMotion1Au, s0, kTenDays));
  report("[cw] dopri5 rtol %.0e: steps %lld (+%lld rejected), final rel pos err %.3e, max %.3e",
         rtol, result.accepted_steps, result.rejected_steps, final_err, worst);
  if (steps)
    *steps = result.accepted_steps;
  return worst;
}

TEST_CASE("CW dopri5 matches the closed form to a tolerance commensurate with rtol",
          "[cw][dopri5]") {
  const double rtols[4] = {1e-9, 1e-10, 1e-11, 1e-12};
  double errors[4];
  long long steps[4];
  for (int i = 0; i < 4; ++i) {
    errors[i] = dopri5_max_relative_error(rtols[i], &steps[i]);
    INFO("rtol " << rtols[i] << " max relative position error " << errors[i]);
    // Measured: max relative position error 0.021-0.025 rtol at every rtol (11-25 steps over
    // ten days: the CW flow is smooth, so Hairer's controller is conservative here). The bound
    // rtol keeps a 40x margin yet fails for a wrong coefficient or a lost order (which leaves
    // errors ~1e-6 or that do not follow rtol).
    CHECK(errors[i] < rtols[i]);
    CHECK(errors[i] > 0.0);
  }
  for (int i = 1; i < 4; ++i) {
    INFO("rtol " << rtols[i - 1] << " -> " << rtols[i]);
    // Each tenfold tightening must pay off: the error falls (measured 8.7-9.9x per decade; a
    // factor 2 is required) and the step count rises.
    CHECK(errors[i] < 0.5 * errors[i - 1]);
    CHECK(steps[i] > steps[i - 1]);
  }
}

// Final error (position, relative) of RK4 over ten days with a fixed step.
double rk4_final_relative_error(double step_s) {
  const TranslationalState s0 = cw_initial_state();
  const TranslationalRhs<NoField> rhs{test::cw_model(kMeanMotion1Au), {}};
  const PropagationSettings ps = test::rk4_settings(kTenDays, step_s);
  NullObserver obs;
  const auto result = propagate(rhs, ps, s0, obs);
  REQUIRE(result.outcome == Outcome::kCompleted);
  REQUIRE(result.t_final_s == kTenDays);
  REQUIRE(result.accepted_steps == static_cast<long long>(std::ceil(kTenDays / step_s)));
  const double err =
      relative_position_error(result.final_state, cw_closed_form(kMeanMotion1Au, s0, kTenDays));
  report("[cw] rk4 step %.0f s: final rel pos err %.3e", step_s, err);
  return err;
}

TEST_CASE("CW RK4 converges at fourth order", "[cw][rk4]") {
  // Steps 43200 .. 5400 s (N h = 8.6e-3 .. 1.1e-3): large enough that the error (1e-10 .. 3e-14
  // relative) stays two decades above accumulated round-off (~1e-16 per step, <= 160 steps).
  const double steps[4] = {43200.0, 21600.0, 10800.0, 5400.0};
  double errors[4];
  for (int i = 0; i < 4; ++i)
    errors[i] = rk4_final_relative_error(steps[i]);
  for (int i = 1; i < 4; ++i) {
    const double ratio = errors[i - 1] / errors[i];
    report("[cw] rk4 error ratio %.0f/%.0f s: %.3f", steps[i - 1], steps[i], ratio);
    INFO("steps " << steps[i - 1] << " -> " << steps[i] << ": error ratio " << ratio);
    // 2^4 = 16 in the asymptotic regime (measured 15.96, 15.99, 15.79; the last one starts to
    // feel round-off). [15, 17] excludes third (8) and fifth (32) order.
    CHECK(ratio > 15.0);
    CHECK(ratio < 17.0);
  }
}

TEST_CASE("CW Jacobi integral of the closed form and of dopri5", "[cw][jacobi]") {
  // physics_refs.md section 5: v^2 - N^2 (3 x^2 - z^2) = 1.2888464713461883e-8 m^2/s^2 for the
  // test case, constant in time.
  const double n = kMeanMotion1Au;
  const auto cw_jacobi = [n](const TranslationalState& s) {
    const Vec3 r = position_m(s), v = velocity_m_s(s);
    return dot(v, v) - n * n * (3.0 * r.x * r.x - r.z * r.z);
  };
  const double ref = 1.2888464713461883e-8;
  const TranslationalState s0 = cw_initial_state();
  // The closed form at any t: the terms of C are ~1e-8 and cancel to ~1e-8, so 1e-12 relative
  // (rounding of terms of size 1e-8) is the honest floor.
  for (double t : {0.0, 86400.0, 3.0e5, kTenDays})
    CHECK(cw_jacobi(cw_closed_form(n, s0, t)) == Approx(ref).epsilon(1e-12));
  // dopri5 at rtol 1e-12: C is a quadratic form of the state, so its relative error is of the
  // order of the state's (~1e-12); 1e-9 leaves margin for the cancellation in C.
  const TranslationalRhs<NoField> rhs{test::cw_model(n), {}};
  test::RecordingObserver obs;
  const auto result = propagate(rhs, test::dopri5_settings(kTenDays, 1e-12, 1e-18), s0, obs);
  REQUIRE(result.outcome == Outcome::kCompleted);
  double worst = 0.0;
  for (const auto& s : obs.s)
    worst = std::fmax(worst, std::fabs(cw_jacobi(s) / ref - 1.0));
  report("[cw] dopri5 rtol 1e-12: max rel Jacobi drift %.3e over %zu points", worst, obs.s.size());
  CHECK(worst < 1e-9);
}

}  // namespace
}  // namespace eglider
