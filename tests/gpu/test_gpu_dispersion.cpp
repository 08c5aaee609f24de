// The dispersion draws computed in a CUDA kernel equal the CPU draws bit for bit, for a plan
// with every distribution kind (a covariance, Latin hypercube entries, a truncated far tail).
#include <catch2/catch.hpp>

#include <cstring>
#include <string>
#include <vector>

#include "host/model/campaign_loader.h"
#include "host/model/dispersion_plan_factory.h"
#include "kernels/dispersion/draw_sample.h"
#include "kernels/gpu/gpu_dispersion.h"
#include "tests/support/campaign_fixture.h"

namespace eglider {
namespace {

std::string campaign_toml() {
  return testing::CampaignToml::minimal()
      .set("campaign", {{"samples", 100000}, {"seed", 20240611}})
      // The full model: under CW a true-anomaly dispersion is refused (it would change nothing).
      .set("orbit", "model", "full")
      .set("spacecraft", "charge_to_mass", -1e-5)
      .set("propagation", "duration", 3600)
      .add_dispersion("initial.position", "normal",
                      {{"covariance", {{0.01, 0.002, 0.0}, {0.002, 0.01, 0.0}, {0.0, 0.0, 0.0025}}},
                       {"latin_hypercube", true}})
      .add_dispersion("initial.velocity", "list",
                      {{"values", {{0, 0, 0}, {1e-4, 0, 0}, {0, -1e-4, 2e-5}}}})
      .add_dispersion("spacecraft.charge_to_mass", "uniform", {{"low", -1.2e-5}, {"high", -0.8e-5}})
      .add_dispersion("spacecraft.mass", "lognormal", {{"sigma", 0.02}, {"latin_hypercube", true}})
      .add_dispersion("spacecraft.radius", "normal", {{"sigma", 0.001}})
      .add_dispersion("field.scale", "truncated_normal",
                      {{"sigma", 0.2}, {"low", 0.5}, {"high", 1.5}})
      .add_dispersion("spacecraft.c_spec", "truncated_normal",
                      {{"mean", 0.43}, {"sigma", 0.01}, {"low", 0.47}, {"high", 0.6}})
      .add_dispersion(
          "orbit.true_anomaly0_deg", "truncated_normal",
          {{"mean", 0}, {"sigma", 10}, {"low", -80}, {"high", -35}, {"latin_hypercube", true}})
      .str();
}

TEST_CASE("GPU dispersion draws equal the CPU draws bit for bit", "[gpu]") {
  const CampaignSettings settings = parse_campaign_toml(campaign_toml(), "gpu_dispersion.toml");
  const long long n = settings.campaign.samples;
  const DispersionPlan plan = make_dispersion_plan(settings, n, settings.campaign.seed);
  REQUIRE(plan.entry_count == 8);

  // Two launches of uneven size: the device result cannot depend on the batch either.
  std::vector<SampleDraws> gpu = draw_samples_gpu(plan, 0, 37001);
  const std::vector<SampleDraws> rest = draw_samples_gpu(plan, 37001, n - 37001);
  gpu.insert(gpu.end(), rest.begin(), rest.end());
  REQUIRE(gpu.size() == static_cast<std::size_t>(n));

  long long mismatches = 0;
  long long first_mismatch = -1;
  for (long long i = 0; i < n; ++i) {
    SampleDraws cpu;
    draw_sample(plan, i, &cpu);
    const SampleDraws& device = gpu[static_cast<std::size_t>(i)];
    const bool same = std::memcmp(cpu.value, device.value, sizeof cpu.value) == 0 &&
                      cpu.dispersed_mask == device.dispersed_mask;
    if (!same) {
      if (first_mismatch < 0)
        first_mismatch = i;
      ++mismatches;
    }
  }
  INFO("first mismatching sample: " << first_mismatch);
  CHECK(mismatches == 0);
}

}  // namespace
}  // namespace eglider
