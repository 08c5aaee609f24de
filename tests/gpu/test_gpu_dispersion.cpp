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

namespace eglider {
namespace {

const std::string kCampaign = R"(
[campaign]
samples = 100000
seed = 20240611
[body]
mu = 0.0017
radius = 14
[spacecraft]
mass = 1.33
radius = 0.065
charge_to_mass = -1e-5
c_abs = 0.14
c_spec = 0.43
c_diff = 0.43
[initial]
position = [177.453, 0, 0]
[propagation]
duration = 3600

[[dispersion]]
target = "initial.position"
distribution = "normal"
covariance = [[0.01, 0.002, 0.0], [0.002, 0.01, 0.0], [0.0, 0.0, 0.0025]]
latin_hypercube = true
[[dispersion]]
target = "initial.velocity"
distribution = "list"
values = [[0, 0, 0], [1e-4, 0, 0], [0, -1e-4, 2e-5]]
[[dispersion]]
target = "spacecraft.charge_to_mass"
distribution = "uniform"
low = -1.2e-5
high = -0.8e-5
[[dispersion]]
target = "spacecraft.mass"
distribution = "lognormal"
sigma = 0.02
latin_hypercube = true
[[dispersion]]
target = "spacecraft.radius"
distribution = "normal"
sigma = 0.001
[[dispersion]]
target = "field.scale"
distribution = "truncated_normal"
sigma = 0.2
low = 0.5
high = 1.5
[[dispersion]]
target = "spacecraft.c_spec"
distribution = "truncated_normal"
mean = 0.43
sigma = 0.01
low = 0.47
high = 0.6
[[dispersion]]
target = "orbit.true_anomaly0_deg"
distribution = "truncated_normal"
mean = 0
sigma = 10
low = -80
high = -35
latin_hypercube = true
)";

TEST_CASE("GPU dispersion draws equal the CPU draws bit for bit", "[gpu]") {
  const CampaignSettings settings = parse_campaign_toml(kCampaign, "gpu_dispersion.toml");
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
