// The hover outputs state the spacecraft potential the hover charge implies: the isolated sphere
// of the campaign's nominal mass and radius, V = (Q/M) M / (4 pi eps0 R), checked against that
// closed form and against the study's spacecraft (megavolts at x = -42 m).
#include <catch2/catch.hpp>

#include <cmath>
#include <sstream>
#include <string>

#include "analysis/hover_curve.h"
#include "host/base/hdf5.h"
#include "host/model/campaign_loader.h"
#include "host/outputs/hover_file.h"
#include "tests/support/temp_dir.h"

namespace eglider {
namespace {

constexpr double kEps0_F_m = 8.8541878128e-12;  // CODATA 2018, written out: independent of eglider
constexpr double kPi = 3.14159265358979323846;

HoverReport default_hover_at_minus_42() {
  const CampaignSettings settings =
      load_campaign_file(std::string(EGLIDER_SOURCE_DIR) + "/campaigns/default.toml");
  HoverReport report{settings, make_analysis_model(settings), {-42.0, -41.0, 2}, {}, {}};
  report.rows = hover_curve(report.model, report.range);
  return report;
}

TEST_CASE("The hover rows give the implied spacecraft potential in volts", "[hover][potential]") {
  const HoverReport report = default_hover_at_minus_42();
  const double mass_kg = report.settings.spacecraft.mass_kg;
  const double radius_m = report.settings.spacecraft.radius_m;
  const nlohmann::ordered_json json = hover_json(report);
  CHECK(json["units"]["spacecraft_potential_V"] == "V");
  const auto& row = json["rows"][0];
  REQUIRE(row["x"].get<double>() == -42.0);
  const double qm = row["qm"].get<double>();
  const double potential_V = row["spacecraft_potential_V"].get<double>();
  CHECK(potential_V == Approx(qm * mass_kg / (4.0 * kPi * kEps0_F_m * radius_m)).epsilon(1e-12));

  // The study's hover charge: Q/M -5.05e-6 C/kg, M 1.33 kg, R 0.065 m: about -0.93 MV.
  const double study_V = -5.05e-6 * 1.33 / (4.0 * kPi * kEps0_F_m * 0.065);
  CHECK(std::fabs(potential_V) > 1e5);
  CHECK(std::fabs(potential_V) < 1e7);
  CHECK(potential_V == Approx(study_V).epsilon(0.05));

  std::ostringstream text;
  print_hover_tables(text, report);
  CHECK(text.str().find("V_sc [V]") != std::string::npos);

  const testing::TempDir dir("hover-potential");
  const std::string path = dir.file("hover.h5");
  write_hover_file(path, report);
  const h5::Handle file = h5::open_file_read(path);
  const h5::Handle dataset = h5::open_dataset(file, "hover/spacecraft_potential_V");
  CHECK(h5::read_string_attribute(dataset, "units") == "V");
  CHECK(h5::read_double_dataset(dataset).at(0) == potential_V);
}

}  // namespace
}  // namespace eglider
