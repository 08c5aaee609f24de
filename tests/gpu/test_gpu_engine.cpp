// The CUDA campaign backend against the CPU backend on the same samples: draws bit-identical,
// outcomes nearly all identical, final states within the texture's float rounding. The default
// campaign's field is gridded: the GPU reads float4 texels (2^-24 relative rounding of each node)
// where the CPU reads FP64 nodes, so trajectories differ at ~1e-8 (measured on an H200: median
// 2.2e-8, max 2.6e-7, no outcome differing in 4000 samples).
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

#include "host/engine/campaign_runner.h"
#include "host/engine/engine_factory.h"
#include "host/model/campaign_loader.h"
#include "host/model/dispersion_plan_factory.h"
#include "host/model/model_factory.h"
#include "kernels/gpu/gpu_engine.h"
#include "tests/gpu/backend_agreement.h"

namespace eglider {
namespace {

TEST_CASE("GPU campaign backend reproduces the CPU backend on the default campaign", "[gpu]") {
  const CampaignSettings settings = parse_campaign_toml(default_campaign_toml(), "default");
  // Several batches of 1500, the last one partial.
  const BackendAgreement a = run_on_both_backends(settings, 4000, 11, 1500, "default campaign");
  CHECK(a.outcome_mismatches <= 4000 / 200);
  // The GPU summary is reduced on the device: it must equal the counts of the copied results.
  CHECK(a.gpu.summary.counts == summarize_outcomes(a.gpu.outputs.results).counts);
  CHECK(a.median_difference() < 1e-6);
}

// GpuEngineTuning changes speed, never results: the refilling dopri5 kernel and the
// register-capped kernels against the default one, every sample's fields bit for bit, on a
// campaign whose samples end in different ways at different times.
TEST_CASE("GPU engine tunings give bit-identical results", "[gpu]") {
  std::string toml(default_campaign_toml());
  const std::string narrow = "sigma = 1.0e-7";
  toml.replace(toml.find(narrow), narrow.size(), "sigma = 2.3e-6");  // about 45 % of Q/M
  CampaignSettings settings = parse_campaign_toml(toml, "divergent default");
  settings.propagation.duration_s = 6.0 * 3600.0;
  const EngineSettings engine = make_engine_settings(settings);
  const CampaignField field = make_campaign_field(settings);
  const long long samples = 20000;
  const DispersionPlan plan = make_dispersion_plan(settings, samples, 3);
  const auto run = [&](GpuEngineTuning tuning) {
    GpuEngine gpu(engine, field.sampler, TextureMode::kPrecise, plan, tuning);
    SampleOutputs out;
    out.resize(samples);
    std::array<long long, kSampleOutcomeCount> counts{};
    gpu.run_batch(0, samples, out.results.data(), out.draws.data(), &counts);
    return std::make_pair(out, counts);
  };
  // The ten doubles after the outcome, compared as one block.
  static_assert(sizeof(SampleResult) == sizeof(double) + 10 * sizeof(double));
  const auto [reference, reference_counts] = run({});
  int kinds = 0;
  for (long long c : reference_counts)
    kinds += c > 0;
  CHECK(kinds >= 3);
  for (const GpuEngineTuning tuning :
       {GpuEngineTuning{0, true}, GpuEngineTuning{3, false}, GpuEngineTuning{4, false}}) {
    const auto [tuned, counts] = run(tuning);
    long long mismatches = 0;
    for (long long i = 0; i < samples; ++i) {
      const SampleResult& a = reference.results[i];
      const SampleResult& b = tuned.results[i];
      mismatches += a.outcome != b.outcome ||
                    std::memcmp(&a.hold_time_s, &b.hold_time_s, sizeof(double) * 10) != 0;
    }
    INFO("min_blocks_per_sm " << tuning.min_blocks_per_sm << ", refill " << tuning.refill_lanes);
    CHECK(mismatches == 0);
    CHECK(counts == reference_counts);
  }
}

}  // namespace
}  // namespace eglider
