// The tricubic-phi field on the GPU against the CPU. Both read the FP64 node derivatives (device
// global memory on the GPU, no texture) through the same tricubic_with_gradient, so the campaign's
// trajectories and the zero-velocity map differ only by the order of floating-point contraction.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "analysis/zero_velocity_map.h"
#include "host/engine/campaign_runner.h"
#include "host/model/campaign_loader.h"
#include "host/model/field_interpolation.h"
#include "tests/gpu/backend_agreement.h"
#include "tests/support/campaign_fixture.h"

namespace eglider {
namespace {

CampaignSettings tricubic_default_campaign() {
  CampaignSettings settings = parse_campaign_toml(default_campaign_toml(), "default");
  settings.field.interpolation = FieldInterpolationChoice::kTricubicPhi;
  return settings;
}

TEST_CASE("GPU campaign backend on the tricubic-phi field reproduces the CPU backend",
          "[gpu][tricubic]") {
  const CampaignSettings settings = tricubic_default_campaign();
  const BackendAgreement a =
      run_on_both_backends(settings, 2000, 5, 800, "default campaign with tricubic-phi");
  // FP64 on both sides: only FMA contraction differs, far below the texture path's 1e-8.
  CHECK(a.outcome_mismatches == 0);
  CHECK(a.median_difference() < 1e-10);
}

TEST_CASE("GPU zero-velocity map on the tricubic-phi field equals the CPU map",
          "[gpu][tricubic][zvc]") {
  const AnalysisModel model =
      make_analysis_model(with_analysis_interpolation(tricubic_default_campaign(), std::nullopt));
  REQUIRE(std::holds_alternative<TricubicGridField>(model.field.sampler));
  ZeroVelocityMapSettings s;
  s.extent_m = {-56.0, 112.0, -42.0, 42.0};
  s.columns = 1024;
  s.rows = 512;
  s.backend = BackendChoice::kCpu;
  const ZeroVelocityMap cpu = compute_zero_velocity_map(model, -6.5e-5, s);
  s.backend = BackendChoice::kGpu;
  const ZeroVelocityMap gpu = compute_zero_velocity_map(model, -6.5e-5, s);
  REQUIRE(gpu.backend == "gpu");
  CHECK(gpu.flags == cpu.flags);
  // A pixel at a zero crossing of U is judged at 1e-6 of the map's largest |U|.
  const double floor =
      1e-6 * std::max(std::abs(cpu.min_potential_m2_s2), std::abs(cpu.max_potential_m2_s2));
  double worst = 0.0;
  for (size_t k = 0; k < cpu.potential_m2_s2.size(); ++k) {
    const double c = cpu.potential_m2_s2[k], g = gpu.potential_m2_s2[k];
    if (!std::isnan(c))
      worst = std::max(worst, std::abs(g - c) / std::max(std::abs(c), floor));
  }
  std::printf("zvc tricubic-phi 1024 x 512: GPU kernel %.3f ms; max relative difference %.3g\n",
              gpu.gpu_kernel_ms, worst);
  CHECK(worst <= 1e-12);
}

}  // namespace
}  // namespace eglider
