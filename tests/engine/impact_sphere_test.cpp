// Impact is the spacecraft's surface reaching the body's: the centre at |r| = R_body + R_sc, with
// the sample's own (dispersed) radius. A free fall from rest under point-mass gravity has the
// radial Kepler closed form for the time to any radius, so each sample's impact time is known.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include "host/engine/engine_factory.h"
#include "host/model/campaign_loader.h"
#include "host/model/dispersion_plan_factory.h"
#include "host/model/model_factory.h"
#include "kernels/engine/run_sample.h"
#include "tests/support/campaign_fixture.h"

namespace eglider {
namespace {

constexpr double kMu = 0.0017, kBodyRadius = 14.0, kStart = 50.0;

// Radial Kepler fall from rest at r0: t(r) = sqrt(r0^3 / (2 mu)) (sqrt(u (1 - u)) + acos(sqrt(u))),
// u = r / r0.
double fall_time_s(double r_m) {
  const double u = r_m / kStart;
  return std::sqrt(kStart * kStart * kStart / (2.0 * kMu)) *
         (std::sqrt(u * (1.0 - u)) + std::acos(std::sqrt(u)));
}

// Gravity only (no SRP, no field, frame terms negligible), three spacecraft radii drawn as a list.
CampaignSettings free_fall_campaign(const char* integrator) {
  const std::string toml =
      testing::CampaignToml::minimal()
          .set("orbit", "period_days", 1e12)
          .set("spacecraft", "srp", "none")
          .set("initial", "position", {kStart, 0, 0})
          .set("propagation", {{"integrator", integrator},
                               {"step", 1.0},
                               {"rtol", 1e-12},
                               {"atol", 1e-14},
                               {"max_step", 100.0},
                               {"duration", 2e4}})
          .add_dispersion("spacecraft.radius", "list", {{"values", {0.065, 0.5, 2.0}}})
          .str();
  return parse_campaign_toml(toml, "impact_sphere.toml");
}

TEST_CASE("A sample impacts when its own surface touches the body", "[engine][events]") {
  for (const char* integrator : {"rk4", "dopri5"}) {
    INFO(integrator);
    const CampaignSettings settings = free_fall_campaign(integrator);
    const EngineSettings engine = make_engine_settings(settings);
    const DispersionPlan plan = make_dispersion_plan(settings, 64, 1);
    std::vector<double> radii_seen;
    for (long long i = 0; i < 64; ++i) {
      SampleDraws draws{};
      const SampleResult r = run_sample(engine, NoField{}, plan, i, &draws);
      const double radius = draws.value[static_cast<int>(DispersionTargetId::kRadius)][0];
      INFO("spacecraft radius " << radius);
      REQUIRE(r.outcome == SampleOutcome::kImpact);
      // RK4 at 1 s and dopri5 at rtol 1e-12 are good to ~1e-10 relative over this fall (the
      // closed-form checks of tests/physics/test_events.cpp); the event is located to 1e-6 s.
      // The centre-crossing time differs by 5 s at R_sc = 0.065 m and by 150 s at 2 m.
      CHECK(r.t_final_s == Approx(fall_time_s(kBodyRadius + radius)).epsilon(1e-9));
      // Altitudes are the centre's above the body's sphere: R_sc at the impact.
      CHECK(r.min_altitude_m == Approx(radius).margin(1e-6));
      radii_seen.push_back(radius);
    }
    CHECK(std::count(radii_seen.begin(), radii_seen.end(), 2.0) > 0);
    CHECK(std::count(radii_seen.begin(), radii_seen.end(), 0.065) > 0);
  }
}

TEST_CASE("The resumable dopri5 sample uses the sample's impact sphere too", "[engine][events]") {
  const CampaignSettings settings = free_fall_campaign("dopri5");
  const EngineSettings engine = make_engine_settings(settings);
  const DispersionPlan plan = make_dispersion_plan(settings, 16, 1);
  Dopri5Sample<NoField, PointMassGravity> lane;
  for (long long i = 0; i < 16; ++i) {
    SampleDraws draws{};
    draw_sample(plan, i, &draws);
    lane.begin(engine, NoField{}, draws);
    while (!lane.done())
      lane.step(engine);
    const SampleResult r = lane.result(engine);
    const double radius = draws.value[static_cast<int>(DispersionTargetId::kRadius)][0];
    REQUIRE(r.outcome == SampleOutcome::kImpact);
    CHECK(r.t_final_s == Approx(fall_time_s(kBodyRadius + radius)).epsilon(1e-9));
  }
}

TEST_CASE("An initial position within the impact sphere is refused", "[engine][campaign]") {
  // 14.05 m is outside the 14 m body but within 14.065 m: the surfaces would already overlap.
  const std::string toml =
      testing::CampaignToml::minimal().set("initial", "position", {14.05, 0, 0}).str();
  CHECK_THROWS_WITH(parse_campaign_toml(toml, "overlap.toml"),
                    Catch::Contains("initial.position") &&
                        Catch::Contains("body.radius + spacecraft.radius = 14.065 m"));
}

}  // namespace
}  // namespace eglider
