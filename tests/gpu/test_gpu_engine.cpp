// The CUDA campaign backend against the CPU backend on the same samples: draws bit-identical,
// outcomes nearly all identical, final states within the texture's float rounding. The default
// campaign's field is gridded: the GPU reads float4 texels (2^-24 relative rounding of each node)
// where the CPU reads FP64 nodes, so trajectories differ at ~1e-8 (measured on an H200: median
// 2.2e-8, max 2.6e-7, no outcome differing in 4000 samples).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <vector>

#include "host/engine/campaign_runner.h"
#include "host/model/campaign_loader.h"

namespace eglider {
namespace {

TEST_CASE("GPU campaign backend reproduces the CPU backend on the default campaign", "[gpu]") {
  const CampaignSettings settings = parse_campaign_toml(default_campaign_toml(), "default");
  RunRequest request;
  request.samples = 4000;
  request.seed = 11;
  request.batch_size = 1500;  // several batches, the last one partial
  request.backend = BackendChoice::kCpu;
  const CampaignRun cpu = run_campaign(settings, request, nullptr);
  request.backend = BackendChoice::kGpu;
  const CampaignRun gpu = run_campaign(settings, request, nullptr);
  REQUIRE(gpu.info.backend == "gpu");
  std::vector<double> differences;
  long long mismatches = 0;
  for (long long i = 0; i < request.samples; ++i) {
    REQUIRE(std::memcmp(&cpu.outputs.draws[i], &gpu.outputs.draws[i], sizeof(SampleDraws)) == 0);
    mismatches += cpu.outputs.results[i].outcome != gpu.outputs.results[i].outcome;
    differences.push_back(
        norm(cpu.outputs.results[i].final_position_m - gpu.outputs.results[i].final_position_m) /
        norm(cpu.outputs.results[i].final_position_m));
  }
  std::sort(differences.begin(), differences.end());
  std::printf(
      "engine GPU vs CPU, default campaign, %lld samples: outcome mismatches %lld, "
      "relative position difference median %.2e max %.2e; held CPU %lld GPU %lld\n",
      request.samples, mismatches, differences[differences.size() / 2], differences.back(),
      cpu.summary.counts[0], gpu.summary.counts[0]);
  CHECK(mismatches <= request.samples / 200);
  // The GPU summary is reduced on the device: it must equal the counts of the copied results.
  CHECK(gpu.summary.counts == summarize_outcomes(gpu.outputs.results).counts);
  CHECK(differences[differences.size() / 2] < 1e-6);
}

}  // namespace
}  // namespace eglider
