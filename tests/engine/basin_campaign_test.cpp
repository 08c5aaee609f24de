// Basin campaigns: the pixel grid, the classification, and a map with a closed-form answer.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "analysis/basin_map.h"
#include "host/base/errors.h"
#include "host/engine/campaign_runner.h"
#include "host/model/campaign_loader.h"
#include "tests/support/campaign_fixture.h"

namespace eglider {
namespace {

// Uniform acceleration a = (Q/M) E_x = 2e-6 m/s^2 along +x with negligible gravity (mu = 1e-15,
// a 1 m body 100 m away) and frame terms (N ~ 2e-18 rad/s): each pixel moves s = a T^2 / 2 =
// 1 m along +x in T = 1000 s on a straight line. The hold sphere (R = 2 m) is convex, so a pixel
// p is held for the duration exactly when both |p - c| < R and |p + s x - c| < R. RK4 is exact
// for this quadratic motion.
testing::CampaignToml uniform_drift() {
  return testing::CampaignToml::minimal()
      .set("campaign", {{"name", "basin-drift"}, {"kind", "basin"}, {"seed", 3}})
      .set("body", {{"mu", 1e-15}, {"radius", 1.0}})
      .set("orbit", "period_days", 1e12)
      .replace_section("spacecraft",
                       {{"mass", 1.0}, {"radius", 0.1}, {"charge_to_mass", 2e-6}, {"srp", "none"}})
      .set("field", {{"source", "uniform"}, {"uniform", {1.0, 0.0, 0.0}}})
      .set("initial", "position", {100.0, 0.0, 0.0})
      .set("propagation",
           {{"integrator", "rk4"}, {"step", 100.0}, {"duration", 1000.0}, {"escape_distance", 1e6}})
      .set("hold", {{"center", {100.0, 0.0, 0.0}}, {"radius", 2.0}})
      .set("basin", {{"plane", "xy"}, {"half_width", {3.0, 3.0}}, {"resolution", {64, 48}}});
}

TEST_CASE("Basin pixels are the grid's cell centres, row-major along the first axis", "[basin]") {
  const CampaignSettings s = parse_campaign_toml(uniform_drift().str(), "basin.toml");
  REQUIRE(s.basin);
  CHECK(s.campaign.samples == 64 * 48);
  const BasinGrid g = make_basin_grid(*s.basin);
  // Pixel (i, j) centre: c - w + (i + 1/2) 2w/n; 6 m over 64 and 48 pixels.
  const Vec3 p0 = basin_pixel_position(g, 0);
  CHECK(p0.x == Approx(100.0 - 3.0 + 0.5 * 6.0 / 64).epsilon(1e-15));
  CHECK(p0.y == Approx(-3.0 + 0.5 * 6.0 / 48).margin(1e-15));
  CHECK(p0.z == 0.0);
  const Vec3 last = basin_pixel_position(g, 64 * 48 - 1);
  CHECK(last.x == Approx(100.0 + 3.0 - 0.5 * 6.0 / 64).epsilon(1e-15));
  CHECK(last.y == Approx(3.0 - 0.5 * 6.0 / 48).epsilon(1e-15));
  const Vec3 p = basin_pixel_position(g, 5 * 64 + 7);
  CHECK(p.x == Approx(100.0 - 3.0 + 7.5 * 6.0 / 64).epsilon(1e-15));
  CHECK(p.y == Approx(-3.0 + 5.5 * 6.0 / 48).margin(1e-15));
}

TEST_CASE("A uniform-drift basin matches the two-endpoint closed form", "[basin]") {
  const CampaignSettings s = parse_campaign_toml(uniform_drift().str(), "basin.toml");
  RunRequest request;
  request.backend = BackendChoice::kCpu;
  request.samples = s.campaign.samples;
  request.seed = s.campaign.seed;
  const CampaignRun run = run_campaign(s, request, nullptr);
  const BasinMap map = make_basin_map(s, run.field, run.outputs);
  REQUIRE(map.classes.size() == 64u * 48u);
  CHECK(map.equilibria.empty());  // the model's equilibria lie inside the body or at 1.7e7 m

  const double radius = 2.0, shift = 0.5 * 2e-6 * 1000.0 * 1000.0;
  long long compared = 0, held = 0;
  for (long long i = 0; i < s.campaign.samples; ++i) {
    const Vec3 p = basin_pixel_position(map.grid, i);
    // The engine applied exactly this initial position.
    REQUIRE(run.outputs.draws[i].value[0][0] == p.x);
    const double start = std::hypot(p.x - 100.0, p.y);
    const double end = std::hypot(p.x + shift - 100.0, p.y);
    // Skip pixels within 1 mm of the sphere: the neglected gravity moves them by < 1e-9 m, the
    // hold test is checked at step ends.
    if (std::abs(start - radius) < 1e-3 || std::abs(end - radius) < 1e-3)
      continue;
    ++compared;
    const bool expect_held = start < radius && end < radius;
    held += expect_held;
    const auto c = static_cast<BasinClass>(map.classes[i]);
    CHECK(c == (expect_held ? BasinClass::kHeld : BasinClass::kOther));
  }
  CHECK(compared > 3000);
  CHECK(held > 300);
  CHECK(map.counts[static_cast<int>(BasinClass::kHeld)] >= held);
}

Equilibrium equilibrium_at(Vec3 r) {
  Equilibrium e{};
  e.position_m = r;
  return e;
}

TEST_CASE("Basin pixel classes: captured near another equilibrium, inside the body", "[basin]") {
  const std::vector<Equilibrium> others = {equilibrium_at({50.0, 0.0, 0.0}),
                                           equilibrium_at({-60.0, 0.0, 0.0})};
  SampleResult r{};
  r.outcome = SampleOutcome::kLostHold;
  r.final_position_m = {-59.0, 0.5, 0.0};
  int by = -2;
  CHECK(classify_basin_pixel(r, {30.0, 0.0, 0.0}, 14.0, others, 2.0, &by) == BasinClass::kCaptured);
  CHECK(by == 1);
  r.final_position_m = {-57.0, 0.0, 0.0};  // 3 m away: beyond the capture radius
  CHECK(classify_basin_pixel(r, {30.0, 0.0, 0.0}, 14.0, others, 2.0, &by) == BasinClass::kOther);
  CHECK(by == -1);
  CHECK(classify_basin_pixel(r, {10.0, 0.0, 0.0}, 14.0, others, 2.0, &by) ==
        BasinClass::kInsideBody);
  r.outcome = SampleOutcome::kImpact;
  CHECK(classify_basin_pixel(r, {30.0, 0.0, 0.0}, 14.0, others, 2.0, &by) == BasinClass::kImpact);
  r.outcome = SampleOutcome::kHeld;
  CHECK(classify_basin_pixel(r, {30.0, 0.0, 0.0}, 14.0, others, 2.0, &by) == BasinClass::kHeld);
  r.outcome = SampleOutcome::kIntegratorFailure;
  CHECK(classify_basin_pixel(r, {30.0, 0.0, 0.0}, 14.0, others, 2.0, &by) == BasinClass::kFailed);
}

void check_refused(const testing::CampaignToml& campaign, const std::string& fragment) {
  try {
    parse_campaign_toml(campaign.str(), "basin.toml");
    FAIL("accepted: " << fragment);
  } catch (const InputError& e) {
    INFO(e.what());
    CHECK(std::string(e.what()).find(fragment) != std::string::npos);
  }
}

TEST_CASE("Basin settings are validated with the key named", "[basin][campaign]") {
  check_refused(uniform_drift().set("basin", "resolution", {1, 48}), "basin.resolution");
  check_refused(uniform_drift().set("basin", "resolution", {64.5, 48}), "basin.resolution");
  check_refused(uniform_drift().set("basin", "half_width", {3.0, -1.0}), "basin.half_width");
  check_refused(uniform_drift().set("basin", "plane", "xw"), "basin.plane");
  check_refused(uniform_drift().set("campaign", "samples", 10), "campaign.samples");
  check_refused(uniform_drift().set("campaign", "kind", "dispersion"), "basin");
  check_refused(uniform_drift().remove_section("basin"), "[basin]");
  check_refused(uniform_drift().add_dispersion("spacecraft.mass", "normal", {{"sigma", 0.1}}),
                "deterministic");
}

}  // namespace
}  // namespace eglider
