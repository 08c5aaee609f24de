// Jacobi integral of the CW problem with point-mass gravity, a uniform field and constant SRP
// (study eq. 37, physics_refs.md section 6: C = |v|^2 + 2U is conserved because the Coriolis
// force does no work), and the gradient of U against the modelled accelerations.
#include <catch2/catch.hpp>

#include <cmath>

#include "kernels/physics/potential.h"
#include "tests/physics/physics_test_support.h"

namespace eglider {
namespace {

using test::report;

// The reference case of physics-notes.md (mu = 0.0017, CW at 1 AU) with charge_to_mass -1e-5
// C/kg in E = (0.05, 0.01, -0.02) V/m and a cannonball SRP of 5.4e-8 m/s^2, shadow off (the
// dynamics are conservative only without a shadow).
DynamicsModel jacobi_model() {
  DynamicsModel model = test::cw_model(test::kMeanMotion1Au, 0.0017);
  model.srp = {true, 5.4e-8, ShadowModelKind::kNone, 14.0};
  model.charge_to_mass_C_kg = -1e-5;
  return model;
}
const UniformField kJacobiField{{0.05, 0.01, -0.02}};

double max_relative_jacobi_drift(double rtol, double* r_min = nullptr, double* r_max = nullptr) {
  const DynamicsModel model = jacobi_model();
  const TranslationalRhs<UniformField> rhs{model, kJacobiField};
  // Starts at 30 m with 7 mm/s along-track (near the 7.5 mm/s circular speed): a trajectory that
  // swings down to 23 m, then is pulled out to ~1.7 km by the field within the day, so gravity,
  // field, SRP and the CW terms all do work on it.
  const TranslationalState s0 = make_translational_state({30.0, 0.0, 0.0}, {2e-4, 7e-3, 5e-4});
  test::RecordingObserver obs;
  const auto result =
      propagate(rhs, test::dopri5_settings(86400.0, rtol, 1e-3 * rtol, {14.0, 1e6, 1e-6}), s0, obs);
  REQUIRE(result.outcome == Outcome::kCompleted);
  const double c0 = jacobi_constant_m2_s2(model, kJacobiField, s0);
  double worst = 0.0, lo = 1e300, hi = 0.0;
  for (const auto& s : obs.s) {
    worst = std::fmax(worst, std::fabs(jacobi_constant_m2_s2(model, kJacobiField, s) / c0 - 1.0));
    lo = std::fmin(lo, norm(position_m(s)));
    hi = std::fmax(hi, norm(position_m(s)));
  }
  report(
      "[jacobi] rtol %.0e: C0 %.6e m^2/s^2, %lld steps, |r| in [%.2f, %.1f] m, max rel drift "
      "%.3e",
      rtol, c0, result.accepted_steps, lo, hi, worst);
  if (r_min)
    *r_min = lo;
  if (r_max)
    *r_max = hi;
  return worst;
}

TEST_CASE("Jacobi constant is conserved over one day", "[jacobi][dopri5]") {
  double r_min = 0.0, r_max = 0.0;
  const double drift = max_relative_jacobi_drift(1e-12, &r_min, &r_max);
  // The trajectory really explores the potential (not a near-equilibrium test).
  CHECK(r_min < 25.0);
  CHECK(r_max > 1000.0);
  // C = -3.7e-5 m^2/s^2 with terms |v|^2 ~ 5e-5 and 2U ~ -9e-5: no cancellation, so C inherits
  // the state's relative error (~rtol per step, measured drift 2e-12 at rtol 1e-12). 1e-10 is
  // the brief's bound; a sign error in any term of U drifts C by O(1) (e.g. SRP: 2 a_p dx ~
  // 1e-4 m^2/s^2 over 1.7 km).
  CHECK(drift < 1e-10);
  // The drift is integration error, not a modelling mismatch: it grows when rtol is loosened.
  const double loose = max_relative_jacobi_drift(1e-8);
  CHECK(loose > 10.0 * drift);
}

// -grad U by central differences, step h per axis.
template <class Field>
Vec3 minus_grad_u(const DynamicsModel& model, const Field& field, Vec3 r, double h) {
  const auto u = [&](Vec3 p) { return effective_potential_m2_s2(model, field, p); };
  return {-(u(r + Vec3{h, 0, 0}) - u(r - Vec3{h, 0, 0})) / (2.0 * h),
          -(u(r + Vec3{0, h, 0}) - u(r - Vec3{0, h, 0})) / (2.0 * h),
          -(u(r + Vec3{0, 0, h}) - u(r - Vec3{0, 0, h})) / (2.0 * h)};
}

TEST_CASE("Effective potential gradient equals force plus frame acceleration at rest", "[jacobi]") {
  const DynamicsModel all = jacobi_model();
  // Each term of U alone, then all together.
  DynamicsModel gravity_only = test::cw_model(0.0, 0.0017);
  DynamicsModel cw_only = test::cw_model(test::kMeanMotion1Au, 0.0);
  DynamicsModel field_only = test::cw_model(0.0, 0.0);
  field_only.charge_to_mass_C_kg = -1e-5;
  DynamicsModel srp_only = test::cw_model(0.0, 0.0);
  srp_only.srp = all.srp;
  const struct {
    const char* name;
    DynamicsModel model;
  } cases[] = {{"gravity", gravity_only},
               {"cw", cw_only},
               {"field", field_only},
               {"srp", srp_only},
               {"all", all}};
  const Vec3 points[] = {
      {30.0, 0.0, 0.0}, {-20.0, 25.0, 5.0}, {100.0, -200.0, 50.0}, {1500.0, 800.0, -900.0}};
  const Vec3 zero{0.0, 0.0, 0.0};
  for (const auto& c : cases) {
    double worst = 0.0;
    for (const Vec3& r : points) {
      const Vec3 expected = force_acceleration_m_s2(c.model, kJacobiField, 0.0, r) +
                            frame_acceleration(c.model.frame, 0.0, r, zero);
      // h = 1e-4 |r|: truncation (h^2/6) U''' / |grad U| ~ (h/r)^2 = 1e-8 for the 1/r term;
      // rounding eps |U| / (h |grad U|) ~ eps r / h = 2e-12. The CW, field and SRP terms are
      // quadratic or linear, so only rounding remains for them (measured <= 8e-13). Tolerance
      // 1e-7 |a| (measured <= 1.0e-8, exactly the (h/r)^2 prediction for gravity).
      const Vec3 numeric = minus_grad_u(c.model, kJacobiField, r, 1e-4 * norm(r));
      const double err = norm(numeric - expected) / norm(expected);
      worst = std::fmax(worst, err);
      INFO(c.name << " at (" << r.x << ", " << r.y << ", " << r.z << "): rel err " << err);
      CHECK(err < 1e-7);
    }
    report("[jacobi] -grad U vs accelerations, %s: worst rel err %.3e", c.name, worst);
  }
}

}  // namespace
}  // namespace eglider
