// What the loader fills in when a file says nothing, and what campaign_to_json writes back.
#include <catch2/catch.hpp>

#include "host/base/errors.h"
#include "host/model/campaign_loader.h"
#include "host/model/field_interpolation.h"
#include "tests/support/campaign_fixture.h"

namespace eglider {
namespace {

using testing::CampaignToml;

// Only the required keys, the numbers written as TOML integers where they can be.
CampaignToml minimal() {
  return CampaignToml::minimal()
      .set("body", "radius", 14)
      .set("spacecraft", "mass", 2)
      .set("initial", "position", {-42, 0, 0})
      .set("propagation", "duration", 3600);
}

TEST_CASE("defaults fill every key the file leaves out", "[campaign]") {
  const CampaignSettings s = parse_campaign_toml(minimal().str(), "minimal.toml");
  CHECK(s.source_path == "minimal.toml");
  CHECK(s.campaign.name == "unnamed");
  CHECK(s.campaign.samples == 1000);
  CHECK(s.campaign.seed == 1);
  CHECK(s.campaign.backend == BackendChoice::kAuto);
  CHECK(s.body.radius_m == 14.0);  // TOML integers are accepted for numbers
  CHECK(s.body.gravity == GravityChoice::kPoint);
  CHECK(s.orbit.model == OrbitModelChoice::kCw);
  CHECK(s.orbit.semi_major_axis_au == 1.0);
  CHECK(s.orbit.eccentricity == 0.0);
  CHECK_FALSE(s.orbit.period_days.has_value());
  CHECK(s.orbit.true_anomaly0_deg == 0.0);
  CHECK(s.spacecraft.mass_kg == 2.0);
  CHECK(s.spacecraft.charge_C == 0.0);
  CHECK(s.spacecraft.charge_to_mass_C_kg == 0.0);
  CHECK(s.spacecraft.srp == SrpChoice::kCannonball);
  CHECK(s.sun.flux_1au_W_m2 == 1361.0);
  CHECK(s.sun.shadow == ShadowChoice::kNone);
  CHECK(s.field.source == FieldSourceChoice::kNone);
  CHECK(s.field.uniform_V_m == std::array<double, 3>{0.0, 0.0, 0.0});
  // Leaving a grid ends the trajectory unless zero field is asked for (docs/campaign-format.md).
  CHECK(s.field.outside == OutsidePolicyChoice::kError);
  CHECK(s.field.plasma_scaling == PlasmaScalingChoice::kNone);
  CHECK(s.initial.velocity_m_s == std::array<double, 3>{0.0, 0.0, 0.0});
  CHECK(s.propagation.integrator == IntegratorChoice::kDopri5);
  CHECK(s.propagation.step_s == 10.0);
  CHECK(s.propagation.duration_s == 3600.0);
  CHECK(s.propagation.rtol == 1e-10);
  CHECK(s.propagation.atol == 1e-12);
  CHECK(s.propagation.min_step_s == 1e-6);
  CHECK(s.propagation.max_step_s == 3600.0);  // the duration
  CHECK(s.propagation.max_steps == 100000000);
  CHECK(s.propagation.escape_distance_m == 10000.0);
  CHECK(s.propagation.event_tolerance_s == 1e-6);
  CHECK(s.hold.center_m == std::array<double, 3>{-42.0, 0.0, 0.0});  // the initial position
  CHECK(s.hold.radius_m == 1.0);
  CHECK(s.dispersions.empty());
}

TEST_CASE("without SRP the optical coefficients default to a black body", "[campaign]") {
  const std::string text =
      minimal()
          .replace_section("spacecraft", {{"mass", 1.33}, {"radius", 0.065}, {"srp", "none"}})
          .set("initial", "position", {100, 0, 0})
          .set("propagation", "duration", 10)
          .str();
  const CampaignSettings s = parse_campaign_toml(text, "none.toml");
  CHECK(s.spacecraft.srp == SrpChoice::kNone);
  CHECK(s.spacecraft.c_abs == 1.0);
  CHECK(s.spacecraft.c_spec == 0.0);
  CHECK(s.spacecraft.c_diff == 0.0);
}

TEST_CASE("charge and charge_to_mass resolve each other", "[campaign]") {
  const CampaignSettings s =
      parse_campaign_toml(minimal().set("spacecraft", "charge_to_mass", -1e-5).str(), "ratio.toml");
  CHECK(s.spacecraft.charge_to_mass_C_kg == -1e-5);
  CHECK(s.spacecraft.charge_C == Approx(-2e-5));

  const CampaignSettings t =
      parse_campaign_toml(minimal().set("spacecraft", "charge", 3e-6).str(), "charge.toml");
  CHECK(t.spacecraft.charge_C == 3e-6);
  CHECK(t.spacecraft.charge_to_mass_C_kg == Approx(1.5e-6));
}

TEST_CASE("potential_V resolves to the charge of the isolated sphere and back", "[campaign]") {
  // minimal(): mass 2 kg, radius 0.065 m. C = 4 pi eps0 R, eps0 from CODATA 2018.
  const double capacitance_F = 4.0 * 3.14159265358979323846 * 8.8541878128e-12 * 0.065;
  const CampaignSettings s =
      parse_campaign_toml(minimal().set("spacecraft", "potential_V", -9e5).str(), "volts.toml");
  CHECK(s.spacecraft.potential_V == -9e5);
  CHECK(s.spacecraft.charge_C == Approx(-9e5 * capacitance_F).epsilon(1e-14));
  CHECK(s.spacecraft.charge_to_mass_C_kg == Approx(-9e5 * capacitance_F / 2.0).epsilon(1e-14));
  CHECK_FALSE(s.spacecraft.charge_given_as_ratio);

  // The resolved charge, given back as spacecraft.charge, gives the same potential.
  const CampaignSettings t = parse_campaign_toml(
      minimal().set("spacecraft", "charge", s.spacecraft.charge_C).str(), "charge.toml");
  CHECK(t.spacecraft.potential_V == Approx(-9e5).epsilon(1e-14));

  const nlohmann::json json = campaign_to_json(s);
  CHECK(json["spacecraft"]["potential_V"] == -9e5);
  CHECK(json["spacecraft"]["charge"].get<double>() == Approx(-9e5 * capacitance_F));
  CHECK(json["spacecraft"]["charge_to_mass"].get<double>() == Approx(-9e5 * capacitance_F / 2.0));
}

TEST_CASE("a charge given in coulomb or C/kg states its potential", "[campaign]") {
  const double capacitance_F = 4.0 * 3.14159265358979323846 * 8.8541878128e-12 * 0.065;
  const CampaignSettings s =
      parse_campaign_toml(minimal().set("spacecraft", "charge_to_mass", -1e-5).str(), "ratio.toml");
  CHECK(s.spacecraft.potential_V == Approx(-2e-5 / capacitance_F));
  const CampaignSettings none = parse_campaign_toml(minimal().str(), "minimal.toml");
  CHECK(none.spacecraft.potential_V == 0.0);
}

TEST_CASE("field.file is resolved relative to the campaign file", "[campaign]") {
  const CampaignSettings relative = parse_campaign_toml(
      minimal().set("field", {{"source", "file"}, {"file", "../fields/sheath.h5"}}).str(),
      "campaigns/run/x.toml");
  CHECK(relative.field.source == FieldSourceChoice::kFile);
  CHECK(relative.field.file == "campaigns/fields/sheath.h5");

  const CampaignSettings absolute = parse_campaign_toml(
      minimal().set("field", {{"source", "file"}, {"file", "/data/sheath.h5"}}).str(),
      "campaigns/x.toml");
  CHECK(absolute.field.file == "/data/sheath.h5");

  const CampaignSettings synthetic = parse_campaign_toml(
      minimal().set("field", {{"source", "synthetic"}, {"model", "debye-sheath"}}).str(), "x.toml");
  CHECK(synthetic.field.source == FieldSourceChoice::kSynthetic);
  CHECK(synthetic.field.model == "debye-sheath");
}

TEST_CASE("dispersion parameters are expanded and the mean filled in", "[campaign]") {
  // The tables start on line 16, each after a blank line.
  const std::string text =
      minimal()
          .blank_line_between_tables()
          .add_dispersion("initial.position", "uniform", {{"low", -50}, {"high", {-40, 1, 1}}})
          .add_dispersion("spacecraft.mass", "lognormal", {{"sigma", 0.1}})
          .add_dispersion("initial.velocity", "list", {{"values", {{0, 0, 0}, {1e-3, 0, 0}}}})
          .add_dispersion("field.scale", "truncated_normal",
                          {{"sigma", 0.2}, {"low", 0.5}, {"high", 1.5}})
          .add_dispersion("spacecraft.charge_to_mass", "normal", {{"mean", -1e-5}, {"sigma", 1e-6}})
          .str();
  const CampaignSettings s = parse_campaign_toml(text, "disp.toml");
  REQUIRE(s.dispersions.size() == 5);

  const DispersionSpec& position = s.dispersions[0];
  CHECK(position.line == 16);
  CHECK(position.low == std::vector<double>{-50.0, -50.0, -50.0});
  CHECK(position.high == std::vector<double>{-40.0, 1.0, 1.0});
  CHECK(position.mean.empty());

  const DispersionSpec& mass = s.dispersions[1];
  CHECK(mass.line == 22);
  REQUIRE(mass.mean.size() == 1);
  CHECK(mass.mean[0] == Approx(std::log(2.0)));  // median = the nominal 2 kg
  CHECK(mass.sigma == std::vector<double>{0.1});

  CHECK(s.dispersions[2].values == std::vector<double>{0.0, 0.0, 0.0, 1e-3, 0.0, 0.0});

  const DispersionSpec& scale = s.dispersions[3];
  CHECK(scale.mean == std::vector<double>{1.0});  // the nominal field scale
  CHECK(scale.low == std::vector<double>{0.5});
  CHECK(scale.high == std::vector<double>{1.5});

  CHECK(s.dispersions[4].mean == std::vector<double>{-1e-5});  // given, although charge is not
}

TEST_CASE("campaign_to_json writes the resolved settings under the file's keys", "[campaign]") {
  const CampaignSettings s = load_campaign_file(EGLIDER_SOURCE_DIR "/campaigns/reference.toml");
  const nlohmann::json json = campaign_to_json(s);

  CHECK(json["source_path"] == s.source_path);
  CHECK(json["campaign"]["name"] == "reference");
  CHECK(json["campaign"]["samples"] == 1000);
  CHECK(json["campaign"]["seed"] == 1);
  CHECK(json["campaign"]["backend"] == "auto");
  CHECK(json["body"]["mu"] == 0.0017);
  CHECK(json["body"]["radius"] == 14.0);
  CHECK(json["body"]["gravity"] == "point");
  CHECK(json["orbit"]["model"] == "cw");
  CHECK(json["orbit"]["period_days"] == 365.25);
  CHECK(json["spacecraft"]["mass"] == 1.33);
  CHECK(json["spacecraft"]["charge"] == 0.0);
  CHECK(json["spacecraft"]["charge_to_mass"] == 0.0);
  CHECK(json["spacecraft"]["srp"] == "cannonball");
  CHECK(json["spacecraft"]["c_spec"] == 0.43);
  CHECK(json["sun"]["flux_1au"] == 1361.0);
  CHECK(json["sun"]["shadow"] == "none");
  CHECK(json["field"] == nlohmann::json{{"source", "synthetic"},
                                        {"model", "study-calibrated"},
                                        {"outside", "zero"},
                                        {"scale", 1.0},
                                        {"parameters", nlohmann::json::object()},
                                        {"grid", "study"},
                                        {"plasma_scaling", "none"},
                                        {"interpolation", "trilinear-e"}});
  CHECK(json["initial"]["position"] == std::vector<double>{177.453, 0.0, 0.0});
  CHECK(json["propagation"]["integrator"] == "dopri5");
  CHECK(json["propagation"]["duration"] == 86400.0);
  CHECK(json["propagation"]["max_step"] == 86400.0);
  CHECK(json["propagation"]["max_steps"] == 100000000);
  CHECK(json["propagation"]["escape_distance"] == 10000.0);
  CHECK(json["hold"]["radius"] == 5.0);
  REQUIRE(json["dispersion"].size() == 2);
  CHECK(json["dispersion"][0] == nlohmann::json{{"target", "initial.position"},
                                                {"distribution", "normal"},
                                                {"latin_hypercube", false},
                                                {"mean", {177.453, 0.0, 0.0}},
                                                {"sigma", {0.1, 0.1, 0.1}}});
}

TEST_CASE("campaign_to_json writes field keys and vector list values as in the file",
          "[campaign]") {
  const std::string text =
      minimal()
          .set("field", {{"source", "uniform"}, {"uniform", {0.1, 0, 0}}})
          .add_dispersion("initial.velocity", "list", {{"values", {{0, 0, 0}, {1e-3, 0, 0}}}})
          .str();
  const nlohmann::json json = campaign_to_json(parse_campaign_toml(text, "x.toml"));
  CHECK(json["orbit"]["period_days"].is_null());
  CHECK(json["field"] == nlohmann::json{{"source", "uniform"},
                                        {"outside", "error"},
                                        {"scale", 1.0},
                                        {"uniform", {0.1, 0.0, 0.0}}});
  CHECK(json["dispersion"][0]["values"] == nlohmann::json{{0.0, 0.0, 0.0}, {1e-3, 0.0, 0.0}});
}

TEST_CASE(
    "field.interpolation defaults to trilinear-e, the analyses take tricubic-phi unless named",
    "[campaign]") {
  const auto synthetic = [](testing::CampaignToml campaign) {
    return parse_campaign_toml(
        campaign.set("field", {{"source", "synthetic"}, {"model", "pic-like"}}).str(), "x.toml");
  };
  const CampaignSettings dispersion = synthetic(minimal());
  CHECK(dispersion.field.interpolation == FieldInterpolationChoice::kTrilinearE);
  CHECK(campaign_to_json(dispersion)["field"]["interpolation"] == "trilinear-e");
  // A basin map propagates: it keeps trilinear-e too.
  CHECK(load_campaign_file(std::string(EGLIDER_SOURCE_DIR) + "/campaigns/basin-default.toml")
            .field.interpolation == FieldInterpolationChoice::kTrilinearE);
  // An analysis takes tricubic-phi unless the file names a scheme; the command's option wins.
  CHECK(with_analysis_interpolation(dispersion, std::nullopt).field.interpolation ==
        FieldInterpolationChoice::kTricubicPhi);
  CHECK(with_analysis_interpolation(dispersion, FieldInterpolationChoice::kTrilinearE)
            .field.interpolation == FieldInterpolationChoice::kTrilinearE);
  const CampaignSettings named = parse_campaign_toml(
      minimal()
          .set("field",
               {{"source", "synthetic"}, {"model", "pic-like"}, {"interpolation", "trilinear-e"}})
          .str(),
      "x.toml");
  CHECK(with_analysis_interpolation(named, std::nullopt).field.interpolation ==
        FieldInterpolationChoice::kTrilinearE);
  CHECK_THROWS_AS(with_analysis_interpolation(parse_campaign_toml(minimal().str(), "x.toml"),
                                              FieldInterpolationChoice::kTricubicPhi),
                  InputError);
}

}  // namespace
}  // namespace eglider
