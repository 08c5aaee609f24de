// The resumable dopri5 sample (Dopri5Sample, kernels/engine/run_sample.h) that the GPU's
// refilling kernel drives one trial at a time, one object per lane reused from sample to
// sample: each result must be bit-identical to the one-call simulate_sample, whatever ran on
// that object before. A wide charge-to-mass dispersion makes samples end in different ways
// (held, lost, impact, left the field) and at different times.
#include <catch2/catch.hpp>

#include <array>
#include <cstring>
#include <string>

#include "host/engine/engine_factory.h"
#include "host/model/campaign_loader.h"
#include "host/model/dispersion_plan_factory.h"
#include "host/model/model_factory.h"
#include "kernels/engine/run_sample.h"

namespace eglider {
namespace {

CampaignSettings divergent_default_campaign() {
  std::string toml(default_campaign_toml());
  const std::string narrow = "sigma = 1.0e-7";
  const auto at = toml.find(narrow);
  REQUIRE(at != std::string::npos);
  toml.replace(at, narrow.size(), "sigma = 2.3e-6");  // about 45 % of the nominal Q/M
  CampaignSettings settings = parse_campaign_toml(toml, "divergent default");
  settings.propagation.duration_s = 6.0 * 3600.0;
  return settings;
}

// Every field, bit for bit (not memcmp of the structs: their padding is unspecified).
bool same_result(const SampleResult& a, const SampleResult& b) {
  const auto same = [](const auto& x, const auto& y) { return std::memcmp(&x, &y, sizeof x) == 0; };
  return a.outcome == b.outcome && same(a.hold_time_s, b.hold_time_s) &&
         same(a.min_altitude_m, b.min_altitude_m) && same(a.max_excursion_m, b.max_excursion_m) &&
         same(a.t_final_s, b.t_final_s) && same(a.final_position_m, b.final_position_m) &&
         same(a.final_velocity_m_s, b.final_velocity_m_s);
}

TEST_CASE("A reused Dopri5Sample gives simulate_sample's results bit for bit", "[engine]") {
  const CampaignSettings settings = divergent_default_campaign();
  const EngineSettings engine = make_engine_settings(settings);
  REQUIRE(engine.propagation.integrator == IntegratorKind::kDopri5);
  const CampaignField field = make_campaign_field(settings);
  const GridField& grid = std::get<GridField>(field.sampler);
  const long long samples = 300;
  const DispersionPlan plan = make_dispersion_plan(settings, samples, 5);
  Dopri5Sample<GridField, PointMassGravity> lane;
  std::array<int, kSampleOutcomeCount> outcomes{};
  int mismatches = 0;
  for (long long i = 0; i < samples; ++i) {
    SampleDraws draws{};
    draw_sample(plan, i, &draws);
    const SampleResult reference = simulate_sample(engine, grid, draws);
    lane.begin(engine, grid, draws);
    while (!lane.done())
      lane.step(engine);
    const SampleResult resumed = lane.result(engine);
    mismatches += !same_result(reference, resumed);
    ++outcomes[static_cast<int>(reference.outcome)];
  }
  CHECK(mismatches == 0);
  // The samples really end in several ways, so lanes are reused after every kind of end.
  int kinds = 0;
  for (int count : outcomes)
    kinds += count > 0;
  CHECK(kinds >= 3);
}

}  // namespace
}  // namespace eglider
