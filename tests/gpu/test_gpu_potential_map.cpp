// The GPU zero-velocity map against the CPU map at 2048 x 2048. Both evaluate the same
// potential_map_pixel over FP64 node values (the gridded field sits in device global memory, not
// in a float texture), and potential_map.cu is built without FMA contraction, so the maps agree to
// rounding: 1e-12 relative is asserted, with the pixel's scale floored at 1e-6 of the map's largest
// |U| so that a pixel at a zero crossing of U is judged at its neighbours' scale.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "analysis/zero_velocity_map.h"
#include "host/model/campaign_loader.h"
#include "tests/support/campaign_fixture.h"

namespace eglider {
namespace {

AnalysisModel model_with_field(const testing::TomlKeys& field) {
  const std::string toml = testing::CampaignToml::minimal()
                               .set("orbit", "period_days", 365.25)
                               .set("field", field)
                               .set("initial", "position", {-42.0, 0.0, 0.0})
                               .set("propagation", "duration", 1.0)
                               .str();
  return make_analysis_model(parse_campaign_toml(toml, "<gpu test>"));
}

ZeroVelocityMapSettings settings_on(BackendChoice backend, MapPlane plane, double offset_m,
                                    std::array<double, 4> extent) {
  ZeroVelocityMapSettings s;
  s.plane = plane;
  s.offset_m = offset_m;
  s.extent_m = extent;
  s.columns = 2048;
  s.rows = 2048;
  s.backend = backend;
  return s;
}

void check_gpu_equals_cpu(const AnalysisModel& model, double qm, MapPlane plane, double offset_m,
                          std::array<double, 4> extent, const char* label) {
  const ZeroVelocityMap cpu = compute_zero_velocity_map(
      model, qm, settings_on(BackendChoice::kCpu, plane, offset_m, extent));
  const ZeroVelocityMap gpu = compute_zero_velocity_map(
      model, qm, settings_on(BackendChoice::kGpu, plane, offset_m, extent));
  REQUIRE(gpu.backend == "gpu");
  REQUIRE(gpu.potential_m2_s2.size() == cpu.potential_m2_s2.size());
  CHECK(gpu.flags == cpu.flags);
  const double floor =
      1e-6 * std::max(std::abs(cpu.min_potential_m2_s2), std::abs(cpu.max_potential_m2_s2));
  double worst = 0.0;
  size_t mismatches = 0, identical = 0;
  for (size_t k = 0; k < cpu.potential_m2_s2.size(); ++k) {
    const double c = cpu.potential_m2_s2[k], g = gpu.potential_m2_s2[k];
    if (std::isnan(c) || std::isnan(g)) {
      mismatches += std::isnan(c) != std::isnan(g);
      continue;
    }
    const double relative = std::abs(g - c) / std::max(std::abs(c), floor);
    worst = std::max(worst, relative);
    mismatches += relative > 1e-12;
    identical += g == c;
  }
  std::printf(
      "zvc %s 2048 x 2048: GPU kernel %.3f ms (%s), GPU map %.3f s, CPU map %.3f s (%s); max "
      "relative difference %.3g, %zu of %zu pixels bit-identical\n",
      label, gpu.gpu_kernel_ms, gpu.device.c_str(), gpu.runtime_s, cpu.runtime_s,
      cpu.device.c_str(), worst, identical, cpu.potential_m2_s2.size());
  CHECK(mismatches == 0);
  CHECK(worst <= 1e-12);
  // The map is not trivially empty: most pixels hold a value.
  CHECK(std::count(cpu.flags.begin(), cpu.flags.end(), kMapPixelInsideBody) <
        static_cast<long>(cpu.flags.size() / 2));
}

TEST_CASE("GPU zero-velocity map equals the CPU map on the study-calibrated study grid",
          "[gpu][zvc]") {
  const AnalysisModel model =
      model_with_field({{"source", "synthetic"}, {"model", "study-calibrated"}});
  // The default campaign's hover charge at x = -42 m (campaigns/default.toml, from eglider
  // hover): an input; the check is CPU-GPU agreement. The study grid's xy extent, and an xz
  // plane off the mirror plane reaching past the grid so that the outside-domain flags and the
  // zero field there are compared too.
  const double qm = -5.05072e-6;
  check_gpu_equals_cpu(model, qm, MapPlane::kXY, 0.0, default_map_extent_m(model, MapPlane::kXY),
                       "study-calibrated xy");
  check_gpu_equals_cpu(model, qm, MapPlane::kXZ, 5.3, {-80.0, 130.0, -60.0, 60.0},
                       "study-calibrated xz");
}

TEST_CASE("GPU zero-velocity map equals the CPU map on a uniform field", "[gpu][zvc]") {
  const AnalysisModel model =
      model_with_field({{"source", "uniform"}, {"uniform", {0.101768, 0.0, 0.0}}});
  check_gpu_equals_cpu(model, -1e-5, MapPlane::kXY, 0.0, {-300.0, 300.0, -300.0, 300.0},
                       "uniform xy");
}

}  // namespace
}  // namespace eglider
