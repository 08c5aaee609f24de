// Heliocentric plasma scaling (fields/synthetic/heliocentric_scaling.h) against closed forms: the
// Debye lengths and surface potentials at 2 AU computed here from the densities, temperatures and
// currents the laws give (physics_refs.md section 3), not from the scaling factors; the campaign
// field regenerated from the scaled parameters; and the default (no scaling) bit-identical.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>

#include "fields/synthetic/heliocentric_scaling.h"
#include "fields/synthetic/synthetic_registry.h"
#include "host/base/errors.h"
#include "host/model/campaign_loader.h"
#include "host/model/field_description.h"
#include "host/model/model_factory.h"

namespace eglider {
namespace {

// CODATA 2018, as in physics_refs.md.
constexpr double kE = 1.602176634e-19, kEps0 = 8.8541878128e-12, kMe = 9.1093837015e-31;
constexpr double kPi = 3.14159265358979323846;

double debye(double n_m3, double t_eV) {
  return std::sqrt(kEps0 * t_eV / (n_m3 * kE));
}

// Sunlit floating potential from the current balance phi_s = T_pe ln(J_ph / (J_e - J_i)), with
// J_e = e n v_the / 4, v_the = sqrt(8 kT_e / (pi m_e)), J_i = e n V and J_ph ~ d^-2 (the 1 AU
// J_ph cancels in a difference).
double balance_potential_V(double d_au, double a_e) {
  const double n = 5.6e6 / (d_au * d_au), te = 15.0 * std::pow(d_au, -a_e);
  const double j_e = kE * n * std::sqrt(8.0 * kE * te / (kPi * kMe)) / 4.0;
  const double j_i = kE * n * 4.0e5;
  const double j_ph = 2.54e-6 / (d_au * d_au);
  return 2.2 * std::log(j_ph / (j_e - j_i));
}

TEST_CASE("Debye lengths at 1 AU match physics_refs", "[fields][scaling]") {
  CHECK(debye_length_m(64e6, 2.2) == Approx(1.37829).epsilon(5e-6));
  CHECK(debye_length_m(5.6e6, 15.0) == Approx(12.1666).epsilon(5e-6));
}

TEST_CASE("The 1 AU currents of the sunlit balance match physics_refs", "[fields][scaling]") {
  // physics_refs.md 1b: J_e = 5.81e-7 A/m^2 and J_i = 3.59e-7 A/m^2 for 5.6 cm^-3, 15 eV, 400 km/s.
  const double j_e = kE * 5.6e6 * std::sqrt(8.0 * kE * 15.0 / (kPi * kMe)) / 4.0;
  CHECK(j_e == Approx(5.81e-7).epsilon(2e-3));
  CHECK(kE * 5.6e6 * 4.0e5 == Approx(3.59e-7).epsilon(2e-3));
}

TEST_CASE("Scaled parameters at 2 AU against the plasma computed there", "[fields][scaling]") {
  const double d = 2.0, a_e = 0.5;
  const PlasmaScaling s = solar_wind_scaling({a_e}, d);
  const nlohmann::ordered_json at_1au = {{"sunlit_surface_potential_V", 9.0},
                                         {"shadowed_surface_potential_V", -43.0},
                                         {"terminator_width_mu", 0.05},
                                         {"l_max", 160},
                                         {"solar_wind_debye_length_m", debye(5.6e6, 15.0)},
                                         {"photoelectron_debye_length_m", debye(64e6, 2.2)},
                                         {"sheath_minimum_height_m", 2.0},
                                         {"sheath_minimum_potential_V", -3.0},
                                         {"sheath_terminator_blend_mu", 0.1},
                                         {"wake_depth_V", 2.0},
                                         {"wake_mach_cone_half_angle_deg", 6.5},
                                         {"wake_length_m", 150.0}};
  const nlohmann::ordered_json at_2au = scale_model_parameters("pic-like", at_1au, s);
  // n ~ d^-2 for both populations, T_e ~ d^-0.5, T_pe constant.
  CHECK(at_2au["solar_wind_debye_length_m"].get<double>() ==
        Approx(debye(5.6e6 / 4.0, 15.0 / std::sqrt(2.0))).epsilon(1e-12));
  CHECK(at_2au["photoelectron_debye_length_m"].get<double>() ==
        Approx(debye(64e6 / 4.0, 2.2)).epsilon(1e-12));
  // The sheath's minimum sits at a fixed number of photoelectron Debye lengths.
  CHECK(at_2au["sheath_minimum_height_m"].get<double>() == Approx(4.0).epsilon(1e-12));
  CHECK(at_2au["sunlit_surface_potential_V"].get<double>() ==
        Approx(9.0 + balance_potential_V(2.0, a_e) - balance_potential_V(1.0, a_e)).epsilon(1e-12));
  CHECK(at_2au["shadowed_surface_potential_V"].get<double>() ==
        Approx(-43.0 / std::sqrt(2.0)).epsilon(1e-12));
  CHECK(at_2au["wake_depth_V"].get<double>() == Approx(2.0 / std::sqrt(2.0)).epsilon(1e-12));
  // Mach cone sin(alpha) = c_s / V with c_s ~ sqrt(T_e); the wake length ~ V / c_s.
  const double cs_factor = std::sqrt(std::pow(2.0, -a_e));
  CHECK(at_2au["wake_mach_cone_half_angle_deg"].get<double>() ==
        Approx(std::asin(std::sin(6.5 * kPi / 180.0) * cs_factor) * 180.0 / kPi).epsilon(1e-12));
  CHECK(at_2au["wake_length_m"].get<double>() == Approx(150.0 / cs_factor).epsilon(1e-12));
  // Shapes, resolutions and photoelectron-set potentials stay.
  CHECK(at_2au["l_max"] == 160);
  CHECK(at_2au["terminator_width_mu"].get<double>() == 0.05);
  CHECK(at_2au["sheath_minimum_potential_V"].get<double>() == -3.0);
}

TEST_CASE("A parameter without a scaling law is refused", "[fields][scaling]") {
  const PlasmaScaling s = solar_wind_scaling({0.5}, 2.0);
  CHECK_THROWS_AS(scale_model_parameters("uniform", {{"e_field_V_m", {1.0, 0.0, 0.0}}}, s),
                  InputError);
  CHECK_THROWS_WITH(scale_model_parameters("uniform", {{"e_field_V_m", {1.0, 0.0, 0.0}}}, s),
                    Catch::Contains("parameter 'e_field_V_m' of synthetic model 'uniform'"));
  CHECK_THROWS_AS(solar_wind_scaling({0.5}, 0.0), InputError);
  // J_e / J_i = 1.62 at 1 AU falls as d^-0.25: below 1 beyond 6.9 AU.
  CHECK_NOTHROW(solar_wind_scaling({0.5}, 6.5));
  CHECK_THROWS_AS(solar_wind_scaling({0.5}, 7.5), InputError);
}

TEST_CASE("The study-calibrated field scales by the laws of the structures its terms stand for",
          "[fields][scaling]") {
  const double d = 2.0, a_e = 0.5;
  const PlasmaScaling s = solar_wind_scaling({a_e}, d);
  const auto model_1au = make_synthetic_model("study-calibrated", nlohmann::json::object(), 14.0);
  const nlohmann::ordered_json at_1au = model_1au->resolved_parameters();
  const nlohmann::ordered_json at_2au = scale_model_parameters("study-calibrated", at_1au, s);
  const double te = std::pow(d, -a_e);
  const double lambda_de = debye(5.6e6 / (d * d), 15.0 * te) / debye(5.6e6, 15.0);
  const auto ratio = [&](const char* key) {
    return at_2au[key].get<double>() / at_1au[key].get<double>();
  };
  CHECK(ratio("extended_field_V_m") == Approx(te / lambda_de).epsilon(1e-12));
  CHECK(ratio("extended_field_radius_m") == Approx(lambda_de).epsilon(1e-12));
  CHECK(ratio("double_layer_height_m") == Approx(d).epsilon(1e-12));
  CHECK(ratio("double_layer_step_V") == 1.0);
  CHECK(ratio("ion_focus_potential_V") == Approx(te).epsilon(1e-12));
  CHECK(ratio("dark_field_reversal_x_m") == Approx(lambda_de).epsilon(1e-12));
  CHECK(ratio("ion_focus_length_m") == Approx(lambda_de).epsilon(1e-12));
  CHECK(ratio("ion_focus_radius_m") == 1.0);
  // At every distance of the study's Table 4 the scaled parameters still make a model, and its
  // surface anchors are the scaled ones.
  for (double distance_au : {0.4, 1.5, 2.2, 2.75, 3.3}) {
    INFO("d = " << distance_au << " AU");
    const nlohmann::ordered_json p =
        scale_model_parameters("study-calibrated", at_1au, solar_wind_scaling({a_e}, distance_au));
    const auto model = make_synthetic_model("study-calibrated", p, 14.0);
    CHECK(model->evaluate({14.0, 0.0, 0.0}).potential_V ==
          Approx(-43.0 * std::pow(distance_au, -a_e)).epsilon(1e-9));
    CHECK(model->evaluate({-14.0, 0.0, 0.0}).potential_V ==
          Approx(9.0 + balance_potential_V(distance_au, a_e) - balance_potential_V(1.0, a_e))
              .epsilon(1e-9));
  }
}

std::string debye_campaign(const std::string& scaling_lines, double distance_au) {
  return "[body]\nmu = 0.0017\nradius = 14.0\n"
         "[orbit]\nsemi_major_axis_au = " +
         std::to_string(distance_au) +
         "\n"
         "[spacecraft]\nmass = 1.33\nradius = 0.065\nsrp = \"none\"\n"
         "[field]\nsource = \"synthetic\"\nmodel = \"debye-sphere\"\n" +
         scaling_lines +
         "parameters = { profile = \"two-term\", dayside_potential_V = 9.0, "
         "nightside_potential_V = -43.0, debye_length_m = 12.166643536652101 }\n"
         "[initial]\nposition = [-42.0, 0.0, 0.0]\n"
         "[propagation]\nduration = 60.0\n";
}

TEST_CASE("The scaled campaign field is the model generated from the scaled plasma",
          "[fields][scaling]") {
  const CampaignSettings s =
      parse_campaign_toml(debye_campaign("plasma_scaling = \"solar-wind\"\n", 2.0), "d2.toml");
  const CampaignField field = make_campaign_field(s);
  const GridField& grid = std::get<GridField>(field.sampler);
  // The two-term profile puts exactly the dayside and nightside potentials on the sub-solar and
  // anti-solar surface points, both grid nodes of the study grid (x = -56 + 30 x 1.4 and
  // -56 + 50 x 1.4 m).
  CHECK(grid.sample({-14.0, 0.0, 0.0}).potential_V ==
        Approx(9.0 + balance_potential_V(2.0, 0.5) - balance_potential_V(1.0, 0.5)).epsilon(1e-9));
  CHECK(grid.sample({14.0, 0.0, 0.0}).potential_V == Approx(-43.0 / std::sqrt(2.0)).epsilon(1e-9));
  const nlohmann::ordered_json described = describe_field(s.field, field.data.get());
  CHECK(described["plasma_scaling"]["law"] == "solar-wind");
  CHECK(described["plasma_scaling"]["distance_au"].get<double>() == 2.0);
  CHECK(described["plasma_scaling"]["parameters_1au"]["dayside_potential_V"].get<double>() == 9.0);
}

TEST_CASE("Without plasma scaling the field is bit-identical to the unscaled model",
          "[fields][scaling]") {
  const CampaignField by_default =
      make_campaign_field(parse_campaign_toml(debye_campaign("", 2.0), "default.toml"));
  const CampaignField explicit_none = make_campaign_field(
      parse_campaign_toml(debye_campaign("plasma_scaling = \"none\"\n", 2.0), "none.toml"));
  const CampaignField scaled = make_campaign_field(
      parse_campaign_toml(debye_campaign("plasma_scaling = \"solar-wind\"\n", 2.0), "scaled.toml"));
  const auto& a = by_default.data->nodes;
  const auto& b = explicit_none.data->nodes;
  REQUIRE(a.size() == b.size());
  CHECK(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
  CHECK(by_default.data->metadata.plasma_scaling.is_null());
  // The check can fail: the scaled field differs.
  CHECK(std::memcmp(a.data(), scaled.data->nodes.data(), a.size() * sizeof(double)) != 0);
  // At 1 AU the parameters as given are those of the scaled model there, so the sub-solar
  // surface value agrees to rounding.
  const CampaignField at_1au = make_campaign_field(
      parse_campaign_toml(debye_campaign("plasma_scaling = \"solar-wind\"\n", 1.0), "1au.toml"));
  CHECK(std::get<GridField>(at_1au.sampler).sample({-14.0, 0.0, 0.0}).potential_V ==
        Approx(9.0).epsilon(1e-12));
}

TEST_CASE("Plasma scaling keys are checked", "[fields][scaling][campaign]") {
  const auto refuse = [](const std::string& toml, const char* message) {
    CHECK_THROWS_WITH(parse_campaign_toml(toml, "bad.toml"), Catch::Contains(message));
  };
  refuse(
      "[body]\nmu = 0.0017\nradius = 14.0\n[spacecraft]\nmass = 1.33\nradius = 0.065\n"
      "srp = \"none\"\n[field]\nsource = \"file\"\nfile = \"x.h5\"\n"
      "plasma_scaling = \"solar-wind\"\n[initial]\nposition = [-42.0, 0.0, 0.0]\n"
      "[propagation]\nduration = 60.0\n",
      "bad.toml:11: field.plasma_scaling: a field file (PIC data) cannot be rescaled");
  refuse(debye_campaign("electron_temperature_exponent = 0.4\n", 1.0),
         "field.electron_temperature_exponent: only used with plasma_scaling = \"solar-wind\"");
  refuse(
      debye_campaign("plasma_scaling = \"solar-wind\"\nelectron_temperature_exponent = 3\n", 1.0),
      "field.electron_temperature_exponent: must be within [-0.5, 1.5]");
  refuse(debye_campaign("plasma_scaling = \"solar-wind\"\n", 1.0) +
             "[[dispersion]]\ntarget = \"orbit.semi_major_axis_au\"\ndistribution = \"uniform\"\n"
             "low = 1.0\nhigh = 2.0\n",
         "dispersion[1].target: orbit.semi_major_axis_au cannot be dispersed");
}

}  // namespace
}  // namespace eglider
