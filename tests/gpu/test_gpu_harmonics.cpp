// Spherical-harmonics gravity on the GPU against the CPU on the same samples: the shipped
// harmonics campaign (degree 4, rotating body, no field, dopri5) with its dispersions. No texture
// is involved, so both backends run the same FP64 operations; the only differences are the
// compilers' (fused multiply-adds, libm), of order 1e-15 per step. Tolerance: final positions
// within 1e-9 relative, every outcome equal.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <vector>

#include "host/engine/campaign_runner.h"
#include "host/model/campaign_loader.h"

namespace eglider {
namespace {

TEST_CASE("GPU spherical-harmonics campaign reproduces the CPU backend", "[gpu]") {
  CampaignSettings settings =
      load_campaign_file(EGLIDER_SOURCE_DIR "/campaigns/reference-harmonics.toml");
  settings.propagation.duration_s = 6.0 * 3600.0;
  REQUIRE(settings.body.gravity == GravityChoice::kSphericalHarmonics);
  RunRequest request;
  request.samples = 2000;
  request.seed = 5;
  request.batch_size = 700;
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
      "engine GPU vs CPU, spherical harmonics (degree 4, rotating), %lld samples: outcome "
      "mismatches %lld, relative position difference median %.2e max %.2e\n",
      request.samples, mismatches, differences[differences.size() / 2], differences.back());
  CHECK(mismatches == 0);
  CHECK(differences.back() < 1e-9);
}

}  // namespace
}  // namespace eglider
