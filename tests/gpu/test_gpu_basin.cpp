// A basin campaign on the GPU against the CPU: the pixels are drawn by the same plane_grid code
// (bit-identical initial positions), and the class images agree except where a trajectory
// passes within the texture's float rounding of a class boundary.
#include <catch2/catch.hpp>

#include <cstdio>
#include <cstring>

#include "analysis/basin_map.h"
#include "host/engine/campaign_runner.h"
#include "host/model/campaign_loader.h"

namespace eglider {
namespace {

TEST_CASE("GPU basin map reproduces the CPU basin map", "[gpu][basin]") {
  // campaigns/basin-default.toml at 64 x 64: the default campaign as a basin of its point.
  CampaignSettings settings = parse_campaign_toml(default_campaign_toml(), "default");
  settings.campaign.kind = CampaignKind::kBasin;
  settings.dispersions.clear();
  settings.basin = BasinSection{
      BasinPlane::kXy, settings.hold.center_m, {20.0, 20.0}, {64, 64}, settings.hold.radius_m};
  settings.campaign.samples = 64 * 64;
  RunRequest request;
  request.samples = settings.campaign.samples;
  request.seed = settings.campaign.seed;
  request.batch_size = 1000;
  request.backend = BackendChoice::kCpu;
  const CampaignRun cpu = run_campaign(settings, request, nullptr);
  request.backend = BackendChoice::kGpu;
  const CampaignRun gpu = run_campaign(settings, request, nullptr);
  REQUIRE(gpu.info.backend == "gpu");
  const BasinMap cpu_map = make_basin_map(settings, cpu.field, cpu.outputs);
  const BasinMap gpu_map = make_basin_map(settings, gpu.field, gpu.outputs);
  long long differing = 0;
  for (long long i = 0; i < request.samples; ++i) {
    REQUIRE(std::memcmp(&cpu.outputs.draws[i], &gpu.outputs.draws[i], sizeof(SampleDraws)) == 0);
    differing += cpu_map.classes[i] != gpu_map.classes[i];
  }
  std::printf("[gpu basin] 64 x 64 default basin: %lld of %lld pixel classes differ; held %lld\n",
              differing, request.samples,
              static_cast<long long>(cpu_map.counts[static_cast<int>(BasinClass::kHeld)]));
  // float4 texels move trajectories by ~1e-8 relative (test_gpu_engine.cpp): at most a few
  // boundary pixels in 4096 may change class.
  CHECK(differing <= 4);
  CHECK(cpu_map.counts[static_cast<int>(BasinClass::kHeld)] > 0);
}

}  // namespace
}  // namespace eglider
