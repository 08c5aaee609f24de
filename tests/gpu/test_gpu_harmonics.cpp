// Spherical-harmonics gravity on the GPU against the CPU on the same samples: the shipped
// harmonics campaign (degree 4, rotating body, no field, dopri5) with its dispersions. No texture
// is involved, so both backends run the same FP64 operations; the only differences are the
// compilers' (fused multiply-adds, libm), of order 1e-15 per step. Tolerance: final positions
// within 1e-9 relative, every outcome equal.
#include <catch2/catch.hpp>

#include "host/engine/campaign_runner.h"
#include "host/model/campaign_loader.h"
#include "tests/gpu/backend_agreement.h"

namespace eglider {
namespace {

TEST_CASE("GPU spherical-harmonics campaign reproduces the CPU backend", "[gpu]") {
  CampaignSettings settings =
      load_campaign_file(EGLIDER_SOURCE_DIR "/campaigns/reference-harmonics.toml");
  settings.propagation.duration_s = 6.0 * 3600.0;
  REQUIRE(settings.body.gravity == GravityChoice::kSphericalHarmonics);
  const BackendAgreement a =
      run_on_both_backends(settings, 2000, 5, 700, "spherical harmonics (degree 4, rotating)");
  CHECK(a.outcome_mismatches == 0);
  CHECK(a.max_difference() < 1e-9);
}

}  // namespace
}  // namespace eglider
