// The GPU polyhedron path against the CPU path on the shipped contact-binary hover campaign: the
// mesh copied to device memory, the polyhedron instantiation of the sample kernels, impact and
// altitude against the shape. Both sides are FP64 with no texture; they differ only by the
// compilers' contraction of a*b+c into FMA and by the order of nothing else, so final states
// agree to about 1e-12 relative over a short propagation (tolerance 1e-9 median, 1e-6 max).
#include <catch2/catch.hpp>

#include "host/engine/campaign_runner.h"
#include "host/model/campaign_loader.h"
#include "tests/gpu/backend_agreement.h"

namespace eglider {
namespace {

TEST_CASE("GPU polyhedron campaign reproduces the CPU backend", "[gpu][polyhedron]") {
  CampaignSettings settings =
      load_campaign_file(EGLIDER_SOURCE_DIR "/campaigns/contact-binary-hover.toml");
  REQUIRE(settings.body.gravity == GravityChoice::kPolyhedron);
  settings.propagation.duration_s = 4.0 * 3600.0;
  for (IntegratorChoice integrator : {IntegratorChoice::kDopri5, IntegratorChoice::kRk4}) {
    settings.propagation.integrator = integrator;
    const BackendAgreement a = run_on_both_backends(
        settings, 2000, 5, 700,
        integrator == IntegratorChoice::kRk4 ? "polyhedron (rk4)" : "polyhedron (dopri5)");
    for (long long i = 0; i < 2000; ++i)
      CHECK(a.gpu.outputs.results[i].min_altitude_m ==
            Approx(a.cpu.outputs.results[i].min_altitude_m).epsilon(1e-9));
    CHECK(a.outcome_mismatches == 0);
    CHECK(a.median_difference() < 1e-9);
    CHECK(a.max_difference() < 1e-6);
  }
}

}  // namespace
}  // namespace eglider
