// The campaigns shipped in campaigns/ load, resolve to what they say, and sit where the study's
// equations put them.
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "host/model/campaign_loader.h"

namespace eglider {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kSpeedOfLight = 299792458.0;
const double kMeanMotion = 2.0 * kPi / (365.25 * 86400.0);  // rad/s, period 365.25 days
constexpr double kMu = 0.0017;

// Cannonball SRP acceleration of the study's spacecraft at 1 AU (m/s^2).
double reference_srp_acceleration() {
  const double radius = 0.065, mass = 1.33;
  const double c_abs = 0.14, c_spec = 0.43, c_diff = 0.43;
  return 1361.0 / kSpeedOfLight * kPi * radius * radius * (c_spec + 13.0 / 9.0 * c_diff + c_abs) /
         mass;
}

// The +x root of 3 N^2 x - mu/x^2 + a_p = 0, by bisection: negative at the surface, positive far
// out, and increasing in between.
double dark_side_equilibrium_x() {
  const auto residual = [](double x) {
    return 3.0 * kMeanMotion * kMeanMotion * x - kMu / (x * x) + reference_srp_acceleration();
  };
  double inside = 14.0, outside = 10000.0;
  for (int i = 0; i < 200; ++i) {
    const double middle = 0.5 * (inside + outside);
    (residual(middle) < 0.0 ? inside : outside) = middle;
  }
  return 0.5 * (inside + outside);
}

TEST_CASE("reference campaign resolves to the study's Tables 1-2", "[campaign]") {
  const CampaignSettings s = load_campaign_file(EGLIDER_SOURCE_DIR "/campaigns/reference.toml");

  CHECK(s.source_path == EGLIDER_SOURCE_DIR "/campaigns/reference.toml");
  CHECK(s.campaign.name == "reference");
  CHECK(s.body.mu_m3_s2 == 0.0017);
  CHECK(s.body.radius_m == 14.0);
  CHECK(s.body.gravity == GravityChoice::kPoint);
  CHECK(s.orbit.model == OrbitModelChoice::kCw);
  CHECK(s.orbit.semi_major_axis_au == 1.0);
  CHECK(s.orbit.eccentricity == 0.0);
  REQUIRE(s.orbit.period_days.has_value());
  CHECK(*s.orbit.period_days == 365.25);
  CHECK(s.spacecraft.mass_kg == 1.33);
  CHECK(s.spacecraft.radius_m == 0.065);
  CHECK(s.spacecraft.charge_C == 0.0);
  CHECK(s.spacecraft.charge_to_mass_C_kg == s.spacecraft.charge_C / s.spacecraft.mass_kg);
  CHECK(s.spacecraft.srp == SrpChoice::kCannonball);
  CHECK(s.spacecraft.c_abs == 0.14);
  CHECK(s.spacecraft.c_spec == 0.43);
  CHECK(s.spacecraft.c_diff == 0.43);
  CHECK(s.sun.flux_1au_W_m2 == 1361.0);
  CHECK(s.sun.shadow == ShadowChoice::kNone);
  // The SYNTHETIC stand-in for the study's PIC field on the study's grid; Q = 0 here, so the zero
  // field beyond the grid's edge, where the Q = 0 point lies, changes nothing.
  CHECK(s.field.source == FieldSourceChoice::kSynthetic);
  CHECK(s.field.model == "study-calibrated");
  CHECK(s.field.grid == SyntheticGridChoice::kStudy);
  CHECK(s.field.outside == OutsidePolicyChoice::kZero);
  CHECK(s.initial.velocity_m_s == std::array<double, 3>{0.0, 0.0, 0.0});
  CHECK(s.propagation.integrator == IntegratorChoice::kDopri5);
  CHECK(s.propagation.duration_s == 86400.0);
  CHECK(s.propagation.step_s == 10.0);
  CHECK(s.propagation.rtol == 1e-10);
  CHECK(s.propagation.atol == 1e-12);
  CHECK(s.propagation.escape_distance_m == 10000.0);
  CHECK(s.hold.center_m == s.initial.position_m);
  CHECK(s.hold.radius_m == 5.0);

  REQUIRE(s.dispersions.size() == 2);
  CHECK(s.dispersions[0].target == "initial.position");
  CHECK(s.dispersions[0].distribution == "normal");
  CHECK(s.dispersions[0].sigma == std::vector<double>{0.1, 0.1, 0.1});
  CHECK(s.dispersions[1].target == "initial.velocity");
  CHECK(s.dispersions[1].sigma == std::vector<double>{1e-5, 1e-5, 1e-5});
}

TEST_CASE("reference initial position is the Q = 0 dark-side equilibrium", "[campaign]") {
  const CampaignSettings s = load_campaign_file(EGLIDER_SOURCE_DIR "/campaigns/reference.toml");
  const double x = dark_side_equilibrium_x();
  CHECK(x == Approx(177.4525).epsilon(1e-6));  // the root itself, independent of the file
  CHECK(s.initial.position_m[0] == Approx(x).epsilon(1e-5));
  // The force balance itself, relative to the gravity term.
  const double file_x = s.initial.position_m[0];
  const double gravity = kMu / (file_x * file_x);
  const double residual =
      3.0 * kMeanMotion * kMeanMotion * file_x - gravity + reference_srp_acceleration();
  CHECK(std::abs(residual) < 1e-5 * gravity);
  CHECK(s.initial.position_m[1] == 0.0);
  CHECK(s.initial.position_m[2] == 0.0);
}

TEST_CASE("uniform-field campaign balances the forces at x = -42 m", "[campaign]") {
  const CampaignSettings s =
      load_campaign_file(EGLIDER_SOURCE_DIR "/campaigns/uniform-field-hover.toml");
  CHECK(s.field.source == FieldSourceChoice::kUniform);
  CHECK(s.spacecraft.charge_to_mass_C_kg == -1e-5);
  CHECK(s.spacecraft.charge_C == Approx(-1.33e-5));
  CHECK(s.propagation.integrator == IntegratorChoice::kRk4);
  CHECK(s.propagation.step_s == 10.0);
  CHECK(s.propagation.duration_s == 86400.0);
  CHECK(s.initial.position_m == std::array<double, 3>{-42.0, 0.0, 0.0});

  const double x = -42.0;
  const double gravity_x = kMu / (x * x);  // toward the centre: +x on the sunlit side
  const double required =
      -(3.0 * kMeanMotion * kMeanMotion * x + gravity_x + reference_srp_acceleration());
  const double electric = s.spacecraft.charge_to_mass_C_kg * s.field.uniform_V_m[0];
  CHECK(electric == Approx(required).epsilon(1e-5));
  CHECK(s.field.uniform_V_m[1] == 0.0);
  CHECK(s.field.uniform_V_m[2] == 0.0);
}

TEST_CASE("the example in docs/campaign-format.md parses", "[campaign]") {
  std::ifstream doc(EGLIDER_SOURCE_DIR "/docs/campaign-format.md");
  std::stringstream text;
  text << doc.rdbuf();
  const std::string markdown = text.str();
  const std::string fence = "```toml\n";
  const std::size_t start = markdown.rfind(fence);  // the full example is the last TOML block
  REQUIRE(start != std::string::npos);
  const std::size_t end = markdown.find("```", start + fence.size());
  REQUIRE(end != std::string::npos);

  const CampaignSettings s = parse_campaign_toml(
      markdown.substr(start + fence.size(), end - start - fence.size()), "campaign-format.md");
  CHECK(s.campaign.samples == 10000);
  CHECK(s.hold.radius_m == 5.0);
  REQUIRE(s.dispersions.size() == 1);
  CHECK(s.dispersions[0].target == "initial.velocity");
}

}  // namespace
}  // namespace eglider
