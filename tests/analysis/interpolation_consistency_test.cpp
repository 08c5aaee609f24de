// The analyses' default interpolation (tricubic-phi): an equilibrium that the search reports
// is a stationary point of the U it maps, checked by finite differences of U alone; and U,
// grad U and the Hessian of the analysis model are one function and its derivatives. The same
// check on trilinear-e shows the inconsistency the scheme removes (issue: U from phi, grad U
// from the separately interpolated E).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <optional>

#include "analysis/equilibria.h"
#include "host/model/campaign_loader.h"
#include "host/model/field_interpolation.h"
#include "tests/support/campaign_fixture.h"

namespace eglider {
namespace {

// The study's spacecraft and asteroid (Tables 1-2) in the synthetic pic-like field on the
// study grid, at a sunlit hovering charge.
constexpr double kQm = -6.5e-5;  // C/kg

AnalysisModel pic_like_model(std::optional<FieldInterpolationChoice> interpolation) {
  const CampaignSettings settings =
      parse_campaign_toml(testing::CampaignToml::minimal()
                              .set("orbit", "period_days", 365.25)
                              .set("initial", "position", {-42.0, 0.0, 0.0})
                              .set("propagation", "duration", 3600.0)
                              .set("field", {{"source", "synthetic"}, {"model", "pic-like"}})
                              .str(),
                          "interpolation_consistency_test.toml");
  return make_analysis_model(with_analysis_interpolation(settings, interpolation));
}

Vec3 axis(int a) {
  return {a == 0 ? 1.0 : 0.0, a == 1 ? 1.0 : 0.0, a == 2 ? 1.0 : 0.0};
}
double component(Vec3 v, int a) {
  return a == 0 ? v.x : (a == 1 ? v.y : v.z);
}

// Central differences of U alone (m/s^2) over +-d. U is about 1e-4 m^2/s^2, so rounding
// contributes 1e-20 / d; within a cell the interpolated phi is a cubic, so the truncation is
// d^2/6 |Q/M phi'''|, up to 3e-11 m/s^2 for d = 1e-3 m in the sheath (phi''' ~ 5 V/m^3).
Vec3 fd_gradient(const AnalysisModel& model, Vec3 r, double d) {
  double g[3];
  for (int a = 0; a < 3; ++a)
    g[a] = (evaluate_potential(model, kQm, r + d * axis(a)).potential_m2_s2 -
            evaluate_potential(model, kQm, r - d * axis(a)).potential_m2_s2) /
           (2.0 * d);
  return {g[0], g[1], g[2]};
}

// The largest |FD grad U| over the equilibria found, against the electric acceleration there.
double worst_stationarity(const AnalysisModel& model, const std::vector<Equilibrium>& found) {
  double worst = 0.0;
  for (const Equilibrium& e : found) {
    const PotentialPoint p = evaluate_potential(model, kQm, e.position_m);
    const double scale = std::fabs(kQm) * norm(p.e_field_V_m);
    worst = std::max(worst, norm(fd_gradient(model, e.position_m, 1e-5)) / scale);
  }
  return worst;
}

std::vector<Equilibrium> equilibria_of(const AnalysisModel& model) {
  EquilibriumSearchSettings search;
  search.region_m = default_analysis_region_m(model);
  return find_equilibria(model, kQm, search);
}

TEST_CASE("tricubic-phi: every equilibrium found sits at a stationary point of the mapped U",
          "[analysis][interpolation]") {
  const AnalysisModel model = pic_like_model(std::nullopt);  // the analyses' default
  REQUIRE(std::holds_alternative<TricubicGridField>(model.field.sampler));
  const std::vector<Equilibrium> found = equilibria_of(model);
  REQUIRE(found.size() >= 2);  // the sunlit hover point and the sheath maximum at least
  const double worst = worst_stationarity(model, found);
  WARN("tricubic-phi: " << found.size()
                        << " equilibria, largest |FD grad U| / |Q/M E| = " << worst);
  // d = 1e-5 m: truncation <= 3e-15 m/s^2 and rounding ~1e-15 m/s^2, against |Q/M E| >= 6e-6
  // m/s^2 at the sheath's equilibria, where the field is steepest.
  CHECK(worst < 1e-7);

  SECTION("trilinear-e: the same check fails, the two interpolants disagree") {
    const AnalysisModel trilinear = pic_like_model(FieldInterpolationChoice::kTrilinearE);
    REQUIRE(std::holds_alternative<GridField>(trilinear.field.sampler));
    const double mismatch = worst_stationarity(trilinear, equilibria_of(trilinear));
    WARN("trilinear-e: largest |FD grad U| / |Q/M E| = " << mismatch);
    CHECK(mismatch > 1e-2);
  }
}

TEST_CASE("tricubic-phi: grad U and the Hessian of the analysis model are U's derivatives",
          "[analysis][interpolation]") {
  const AnalysisModel model = pic_like_model(FieldInterpolationChoice::kTricubicPhi);
  const double d = 1e-3;
  for (Vec3 r : {Vec3{-42.3, 0.6, 1.1}, Vec3{-17.05, -0.2, 0.3}, Vec3{30.7, 12.4, -8.9},
                 Vec3{75.2, 22.1, 0.4}}) {
    const PotentialPoint p = evaluate_potential(model, kQm, r);
    const double scale = std::max(norm(p.gradient_m_s2), std::fabs(kQm) * norm(p.e_field_V_m));
    CHECK(norm(fd_gradient(model, r, d) - p.gradient_m_s2) <= 1e-6 * scale);
    for (int a = 0; a < 3; ++a) {
      const Vec3 dg = evaluate_potential(model, kQm, r + d * axis(a)).gradient_m_s2 -
                      evaluate_potential(model, kQm, r - d * axis(a)).gradient_m_s2;
      for (int b = 0; b < 3; ++b) {
        // The Hessian jumps at cell faces (the interpolant is C1): none of these points is
        // within d of one (cells of 1.4 m).
        CHECK(component(dg, b) / (2.0 * d) ==
              Approx(p.hessian_s2.m[b][a]).margin(1e-7 * std::fabs(kQm)));
      }
    }
  }
}

}  // namespace
}  // namespace eglider
