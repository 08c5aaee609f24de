// Dispersed rotational elements (body.spin_axis_ra_deg, body.spin_axis_dec_deg,
// body.prime_meridian_deg, body.rotation_rate_deg_per_day): each sample of a spherical-harmonics
// campaign turns its gravity field with the elements it drew, by the IAU closed form
// W(t) = W0 + W_dot (d0 + t), and a sample that draws the nominal elements keeps the campaign's
// rotation exactly.
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "host/engine/engine_factory.h"
#include "host/model/campaign_loader.h"
#include "host/model/dispersion_plan_factory.h"
#include "kernels/dispersion/draw_sample.h"
#include "kernels/engine/run_sample.h"
#include "kernels/physics/gravity.h"

namespace eglider {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;
const std::string kCampaign = EGLIDER_SOURCE_DIR "/campaigns/reference-harmonics.toml";

// campaigns/reference-harmonics.toml with one more [[dispersion]] table (its paths still resolve
// beside the file).
CampaignSettings harmonics_campaign_with(const std::string& dispersion) {
  std::ifstream in(kCampaign);
  std::stringstream text;
  text << in.rdbuf();
  return parse_campaign_toml(text.str() + "\n[[dispersion]]\n" + dispersion + "\n", kCampaign);
}

struct DrawnSetup {
  double drawn;  // the sample's value of the dispersed element
  SampleSetup setup;
};

// Sample i of the campaign: the value it drew for `target` and its setup.
DrawnSetup setup_of(const CampaignSettings& settings, DispersionTargetId target, long long i) {
  const EngineSettings engine = make_engine_settings(settings);
  const DispersionPlan plan = make_dispersion_plan(settings, 64, 1);
  SampleDraws draws{};
  draw_sample(plan, i, &draws);
  return {draws.value[static_cast<int>(target)][0], make_sample_setup(engine, draws)};
}

BodyRotation drawn_rotation(const std::string& dispersion, DispersionTargetId target) {
  return setup_of(harmonics_campaign_with(dispersion), target, 0).setup.model.gravity.rotation;
}

TEST_CASE("A drawn prime meridian and rate set the sample's rotation by the IAU closed form",
          "[rotation][dispersion]") {
  // The campaign's W0 epoch is its t = 0 (d0 = 0): W(0) = W0, W_dot in rad/s.
  const CampaignSettings settings = harmonics_campaign_with(
      "target = \"body.prime_meridian_deg\"\ndistribution = \"uniform\"\nlow = -180.0\n"
      "high = 540.0");
  for (long long i = 0; i < 64; ++i) {
    const DrawnSetup s = setup_of(settings, DispersionTargetId::kPrimeMeridianDeg, i);
    REQUIRE(s.drawn >= -180.0);
    REQUIRE(s.drawn <= 540.0);
    CHECK(s.setup.model.gravity.rotation.prime_meridian_t0_rad ==
          Approx(s.drawn * kDeg).epsilon(1e-15).margin(1e-15));
    CHECK(s.setup.model.gravity.rotation.rate_rad_s == Approx(kDeg / 86400.0).epsilon(1e-15));
  }
  const CampaignSettings rates = harmonics_campaign_with(
      "target = \"body.rotation_rate_deg_per_day\"\ndistribution = \"normal\"\nsigma = 3.0");
  for (long long i = 0; i < 64; ++i) {
    const DrawnSetup s = setup_of(rates, DispersionTargetId::kRotationRateDegPerDay, i);
    CHECK(s.setup.model.gravity.rotation.rate_rad_s ==
          Approx(s.drawn * kDeg / 86400.0).epsilon(1e-15).margin(1e-30));
    CHECK(s.setup.model.gravity.rotation.prime_meridian_t0_rad == 0.0);  // W0 = 0, d0 = 0
  }
}

TEST_CASE(
    "Drawing the nominal elements keeps the campaign's rotation, and a full turn changes nothing",
    "[rotation][dispersion]") {
  // A list of one value: every sample draws it.
  const std::string nominal_w0 =
      "target = \"body.prime_meridian_deg\"\ndistribution = \"list\"\nvalues = [0.0]";
  // The model points into the settings' coefficients: keep them alive.
  const CampaignSettings settings = harmonics_campaign_with(nominal_w0);
  const EngineSettings engine = make_engine_settings(settings);
  const BodyRotation nominal = engine.nominal_model.gravity.rotation;
  const BodyRotation drawn = drawn_rotation(nominal_w0, DispersionTargetId::kPrimeMeridianDeg);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      CHECK(drawn.equator_from_ecliptic.m[i][j] == nominal.equator_from_ecliptic.m[i][j]);
  CHECK(drawn.prime_meridian_t0_rad == nominal.prime_meridian_t0_rad);
  CHECK(drawn.rate_rad_s == nominal.rate_rad_s);
  // W0 = 360 deg: the degree-4 field at a point near the body, over half a day, as at W0 = 0.
  GravityModel turned = engine.nominal_model.gravity;
  turned.rotation = drawn_rotation(
      "target = \"body.prime_meridian_deg\"\ndistribution = \"list\"\nvalues = [360.0]",
      DispersionTargetId::kPrimeMeridianDeg);
  const FrameModel& frame = engine.nominal_model.frame;
  for (double t_s : {0.0, 3600.0, 43200.0}) {
    const Vec3 r{-21.0, 6.0, 4.5};
    const Vec3 a0 =
        SphericalHarmonicsGravity::acceleration(engine.nominal_model.gravity, frame, t_s, r);
    const Vec3 a1 = SphericalHarmonicsGravity::acceleration(turned, frame, t_s, r);
    CHECK(norm(a1 - a0) <= 1e-13 * norm(a0));
  }
}

TEST_CASE("A drawn spin axis turns the field: the pole's tilt shows in the acceleration",
          "[rotation][dispersion]") {
  // A tilted pole moves the body's equatorial bulge, so the same RIC point feels a different
  // field; the nominal draw (dec 90) feels the campaign's.
  const std::string nominal_dec =
      "target = \"body.spin_axis_dec_deg\"\ndistribution = \"list\"\nvalues = [90.0]";
  const CampaignSettings settings = harmonics_campaign_with(nominal_dec);
  const EngineSettings engine = make_engine_settings(settings);
  const FrameModel& frame = engine.nominal_model.frame;
  const Vec3 r{-21.0, 6.0, 4.5};
  GravityModel same = engine.nominal_model.gravity, tilted = engine.nominal_model.gravity;
  same.rotation = drawn_rotation(nominal_dec, DispersionTargetId::kSpinAxisDecDeg);
  tilted.rotation = drawn_rotation(
      "target = \"body.spin_axis_dec_deg\"\ndistribution = \"list\"\nvalues = [30.0]",
      DispersionTargetId::kSpinAxisDecDeg);
  const Vec3 nominal =
      SphericalHarmonicsGravity::acceleration(engine.nominal_model.gravity, frame, 0.0, r);
  CHECK(norm(SphericalHarmonicsGravity::acceleration(same, frame, 0.0, r) - nominal) == 0.0);
  CHECK(norm(SphericalHarmonicsGravity::acceleration(tilted, frame, 0.0, r) - nominal) >
        1e-6 * norm(nominal));
}

}  // namespace
}  // namespace eglider
