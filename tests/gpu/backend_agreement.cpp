#include "tests/gpu/backend_agreement.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdio>
#include <cstring>

namespace eglider {

BackendAgreement run_on_both_backends(const CampaignSettings& settings, long long samples,
                                      unsigned long long seed, long long batch_size,
                                      const char* label) {
  RunRequest request;
  request.samples = samples;
  request.seed = seed;
  request.batch_size = batch_size;
  request.backend = BackendChoice::kCpu;
  BackendAgreement a;
  a.cpu = run_campaign(settings, request, nullptr);
  request.backend = BackendChoice::kGpu;
  a.gpu = run_campaign(settings, request, nullptr);
  REQUIRE(a.gpu.info.backend == "gpu");
  for (long long i = 0; i < samples; ++i) {
    REQUIRE(std::memcmp(&a.cpu.outputs.draws[i], &a.gpu.outputs.draws[i], sizeof(SampleDraws)) ==
            0);
    const SampleResult& c = a.cpu.outputs.results[i];
    const SampleResult& g = a.gpu.outputs.results[i];
    a.outcome_mismatches += c.outcome != g.outcome;
    a.position_differences.push_back(norm(c.final_position_m - g.final_position_m) /
                                     norm(c.final_position_m));
  }
  std::sort(a.position_differences.begin(), a.position_differences.end());
  std::printf(
      "engine GPU vs CPU, %s, %lld samples: outcome mismatches %lld, relative position "
      "difference median %.2e max %.2e; held CPU %lld GPU %lld\n",
      label, samples, a.outcome_mismatches, a.median_difference(), a.max_difference(),
      a.cpu.summary.counts[0], a.gpu.summary.counts[0]);
  return a;
}

}  // namespace eglider
