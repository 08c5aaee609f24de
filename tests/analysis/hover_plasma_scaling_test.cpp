// The distance sweep with the heliocentric plasma scaling (docs/heliocentric-scaling.md): the
// field regenerated at each distance, and every output (JSON, HDF5 attributes, text) saying
// which choice was made.
#include <catch2/catch.hpp>

#include <cmath>
#include <sstream>
#include <string>

#include "analysis/hover_curve.h"
#include "host/base/hdf5.h"
#include "host/model/campaign_loader.h"
#include "host/outputs/hover_file.h"
#include "tests/support/campaign_fixture.h"
#include "tests/support/temp_dir.h"

namespace eglider {
namespace {

// The screened sphere through +9 V (sub-solar) and -43 V (anti-solar) with the 1 AU solar-wind
// Debye length: a field with a plasma the laws can scale.
CampaignSettings debye_campaign(const char* plasma_scaling) {
  const testing::TomlValue parameters = testing::TomlValue::table(
      {{"profile", "two-term"}, {"dayside_potential_V", 9.0}, {"nightside_potential_V", -43.0}});
  const std::string text = testing::CampaignToml::minimal()
                               .set("orbit", "period_days", 365.25)
                               .set("spacecraft", "charge_to_mass", -1e-5)
                               .set("field", {{"source", "synthetic"},
                                              {"model", "debye-sphere"},
                                              {"parameters", parameters},
                                              {"plasma_scaling", plasma_scaling}})
                               .set("initial", "position", {-42.0, 0.0, 0.0})
                               .set("propagation", "duration", 600.0)
                               .str();
  return parse_campaign_toml(text, "<scaling test>");
}

HoverReport distance_sweep(const CampaignSettings& settings, std::vector<double> distances) {
  HoverReport report{settings, make_analysis_model(settings), {-50.0, -20.0, 31}, {}, {}};
  report.rows = hover_curve(report.model, report.range);
  const FieldAtDistance at = [&settings](double d) {
    CampaignSettings moved = settings;
    moved.orbit.semi_major_axis_au = d;
    return make_campaign_field(moved);
  };
  const bool scaled = settings.field.plasma_scaling == PlasmaScalingChoice::kSolarWind;
  report.sweeps.push_back(
      {HoverSweepParameter::kDistance, 1.0,
       sweep_hover(report.model, 0.065, HoverSweepParameter::kDistance, distances, report.range,
                   report.rows, scaled ? at : FieldAtDistance())});
  return report;
}

TEST_CASE("A scaled distance sweep regenerates the field and at 1 AU gives the campaign field",
          "[hover][scaling]") {
  const HoverReport report = distance_sweep(debye_campaign("solar-wind"), {1.0, 2.0});
  const auto& curves = report.sweeps[0].curves;
  int compared = 0;
  for (size_t i = 0; i < report.rows.size(); ++i) {
    if (!report.rows[i].hover)
      continue;
    // At the campaign's distance the regenerated model is the campaign's to rounding.
    CHECK(curves[0].rows[i].e_x_V_m == Approx(report.rows[i].e_x_V_m).epsilon(1e-12));
    CHECK(*curves[0].qm_normalized[i] == Approx(1.0).epsilon(1e-9));
    // At 2 AU the screening length grows (x 2^0.75) and the field is another one.
    CHECK(std::fabs(curves[1].rows[i].e_x_V_m / report.rows[i].e_x_V_m - 1.0) > 1e-3);
    ++compared;
  }
  CHECK(compared > 20);
  CHECK(curves[1].plasma_scaling["distance_au"].get<double>() == 2.0);
}

TEST_CASE("The sweep outputs say whether the plasma was scaled", "[hover][scaling]") {
  for (const char* choice : {"none", "solar-wind"}) {
    INFO(choice);
    const bool scaled = std::string(choice) == "solar-wind";
    const HoverReport report = distance_sweep(debye_campaign(choice), {2.0});
    const nlohmann::ordered_json json = hover_json(report);
    CHECK(json["plasma_scaling"]["law"] == choice);
    const auto& curve = json["sweeps"]["distance_au"]["curves"][0];
    if (scaled) {
      CHECK(curve["plasma_scaling"]["law"] == "solar-wind");
      CHECK(curve["plasma_scaling"]["distance_au"].get<double>() == 2.0);
    } else {
      CHECK(curve["plasma_scaling"] == "none");
    }
    CHECK((json["held_fixed"]["distance_au"].get<std::string>().find("NOT held") !=
           std::string::npos) == scaled);

    const testing::TempDir dir("hover-scaling");
    const std::string path = dir.file("hover.h5");
    write_hover_file(path, report);
    const h5::Handle file = h5::open_file_read(path);
    CHECK(nlohmann::json::parse(h5::read_string_attribute(file, "plasma_scaling"))["law"] ==
          choice);
    const h5::Handle group = h5::open_group(file, "/hover/sweep_distance_au");
    const auto per_value =
        nlohmann::json::parse(h5::read_string_attribute(group, "plasma_scaling_per_value"));
    REQUIRE(per_value.size() == 1);
    CHECK((per_value[0].is_object() && per_value[0]["distance_au"] == 2.0) == scaled);

    std::ostringstream text;
    print_hover_tables(text, report);
    CHECK((text.str().find("plasma    solar-wind from 1 AU") != std::string::npos) == scaled);
    CHECK(text.str().find("plasma    sweeps: ") != std::string::npos);
  }
}

}  // namespace
}  // namespace eglider
