// The GPU polyhedron path against the CPU path on the shipped contact-binary hover campaign: the
// mesh copied to device memory, the polyhedron instantiation of the sample kernels, impact and
// altitude against the shape. Both sides are FP64 with no texture; they differ only by the
// compilers' contraction of a*b+c into FMA and by the order of nothing else, so final states
// agree to about 1e-12 relative over a short propagation (tolerance 1e-9 median, 1e-6 max).
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstring>
#include <vector>

#include "host/engine/campaign_runner.h"
#include "host/model/campaign_loader.h"

namespace eglider {
namespace {

TEST_CASE("GPU polyhedron campaign reproduces the CPU backend", "[gpu][polyhedron]") {
  CampaignSettings settings =
      load_campaign_file(EGLIDER_SOURCE_DIR "/campaigns/contact-binary-hover.toml");
  REQUIRE(settings.body.gravity == GravityChoice::kPolyhedron);
  settings.propagation.duration_s = 4.0 * 3600.0;
  for (IntegratorChoice integrator : {IntegratorChoice::kDopri5, IntegratorChoice::kRk4}) {
    settings.propagation.integrator = integrator;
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
      CHECK(gpu.outputs.results[i].min_altitude_m ==
            Approx(cpu.outputs.results[i].min_altitude_m).epsilon(1e-9));
    }
    std::sort(differences.begin(), differences.end());
    std::printf(
        "polyhedron GPU vs CPU (%s), %lld samples: outcome mismatches %lld, relative position "
        "difference median %.2e max %.2e; held CPU %lld GPU %lld, impact CPU %lld GPU %lld\n",
        integrator == IntegratorChoice::kRk4 ? "rk4" : "dopri5", request.samples, mismatches,
        differences[differences.size() / 2], differences.back(), cpu.summary.counts[0],
        gpu.summary.counts[0], cpu.summary.counts[2], gpu.summary.counts[2]);
    CHECK(mismatches == 0);
    CHECK(differences[differences.size() / 2] < 1e-9);
    CHECK(differences.back() < 1e-6);
  }
}

}  // namespace
}  // namespace eglider
