// The sub-solar hover curve (study eq. 43/47) and its sweeps (Tables 3-4) against closed forms
// written out here from the study's equations, independent of the physics core.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <string>
#include <vector>

#include "analysis/hover_curve.h"
#include "host/base/hdf5.h"
#include "host/model/campaign_loader.h"
#include "host/outputs/hover_file.h"
#include "kernels/physics/constants.h"
#include "tests/support/campaign_fixture.h"
#include "tests/support/temp_dir.h"

namespace eglider {
namespace {

// The reference spacecraft and body of campaigns/default.toml, reference.toml and
// uniform-field-hover.toml (study Tables 1-2): N from the 365.25-day period, the cannonball SRP
// at 1 AU a_p = (Phi/c) pi R^2 (C_ps + 13/9 C_pd + C_pa) / M.
constexpr double kMu = 0.0017;
constexpr double kMass = 1.33;
constexpr double kRadius = 0.065;
const double kN = 2.0 * constants::kPi / (365.25 * 86400.0);
const double kCannonball = 0.43 + 13.0 / 9.0 * 0.43 + 0.14;

double srp_m_s2(double radius_m, double distance_au) {
  return 1361.0 / 299792458.0 * constants::kPi * radius_m * radius_m * kCannonball / kMass /
         (distance_au * distance_au);
}

// -(3 N^2 x + a_g,x + a_p,x) on y = z = 0; a_g,x = -mu x / |x|^3 points at the centre.
double needed_m_s2(double x, double n, double srp) {
  return -(3.0 * n * n * x - kMu * x / std::pow(std::fabs(x), 3) + srp);
}

CampaignSettings campaign(const std::string& name) {
  return load_campaign_file(EGLIDER_SOURCE_DIR "/campaigns/" + name);
}

// The study grid with a linear field E = e0 + G r: smooth, so the Hessian (the gradient of the E
// interpolant) must agree with finite differences of grad U, and trilinear sampling is exact.
constexpr double kE0 = 0.05;   // V/m
constexpr double kGxx = 2e-4;  // V/m^2
CampaignSettings linear_field_campaign() {
  const testing::TomlValue parameters =
      testing::TomlValue::table({{"e0_V_m", {kE0, 0.0, 0.0}},
                                 {"gradient_V_m2", {{kGxx, 0, 0}, {0, -1e-4, 0}, {0, 0, -1e-4}}}});
  const std::string text =
      testing::CampaignToml::minimal()
          .set("spacecraft", "charge_to_mass", -1e-5)
          .set("orbit", "period_days", 365.25)
          .set("field", {{"source", "synthetic"}, {"model", "linear"}, {"parameters", parameters}})
          .set("initial", "position", {-42.0, 0.0, 0.0})
          .set("propagation", "duration", 600.0)
          .str();
  return parse_campaign_toml(text, "<linear-field test>");
}

void check_identity(const std::vector<HoverRow>& rows, double n, double srp, int min_rows) {
  int checked = 0;
  for (const HoverRow& row : rows) {
    const double expected = needed_m_s2(row.x_m, n, srp);
    CHECK(row.needed_electric_acceleration_m_s2 == Approx(expected).epsilon(1e-12));
    if (!row.hover)
      continue;
    CHECK(row.hover->charge_to_mass_C_kg * row.e_x_V_m == Approx(expected).epsilon(1e-12));
    ++checked;
  }
  CHECK(checked >= min_rows);
}

TEST_CASE("Hover identity (Q/M) E_x = -(3N^2 x + a_g,x + a_p,x) on the default field", "[hover]") {
  const AnalysisModel model = make_analysis_model(campaign("default.toml"));
  const HoverCurveSettings range = default_hover_settings(model, 241);
  // The study grid spans x = -56 .. 112 m (121 nodes of 1.4 m, body centre at node 40).
  CHECK(range.from_m == Approx(-56.0).epsilon(1e-12));
  CHECK(range.to_m == Approx(112.0).epsilon(1e-12));
  check_identity(hover_curve(model, range), kN, srp_m_s2(kRadius, 1.0), 190);
}

TEST_CASE("Hover on the uniform field: the closed form, its sign and magnitude", "[hover]") {
  const AnalysisModel model = make_analysis_model(campaign("uniform-field-hover.toml"));
  const std::vector<HoverRow> rows = hover_curve(model, {-300.0, 300.0, 61});
  check_identity(rows, kN, srp_m_s2(kRadius, 1.0), 58);
  const double e_x = 0.101768;  // the campaign's uniform field, V/m
  for (const HoverRow& row : rows) {
    CHECK(row.e_x_V_m == e_x);
    REQUIRE(row.hover);
    CHECK(row.hover->charge_to_mass_C_kg ==
          Approx(needed_m_s2(row.x_m, kN, srp_m_s2(kRadius, 1.0)) / e_x).epsilon(1e-12));
  }
  // The campaign chose E_x so that Q/M = -1e-5 C/kg hovers at x = -42 m (its comment rounds E_x
  // to 6 digits, hence 1e-5 relative).
  const HoverRow& sunlit =
      *std::find_if(rows.begin(), rows.end(), [](const HoverRow& r) { return r.x_m == -40.0; });
  const std::vector<HoverRow> at_42 = hover_curve(model, {-42.0, -41.0, 2});
  CHECK(at_42[0].hover->charge_to_mass_C_kg == Approx(-1e-5).epsilon(1e-5));
  // Sunlit: gravity pulls toward +x, so a negative charge (force along -E) holds the point.
  CHECK(sunlit.hover->charge_to_mass_C_kg < 0.0);
  // Dark side at 100 m: gravity (-1.7e-7) exceeds SRP (+5.4e-8), the charge must push away.
  const HoverRow& dark =
      *std::find_if(rows.begin(), rows.end(), [](const HoverRow& r) { return r.x_m == 100.0; });
  const double dark_expected = (kMu / 1e4 - 3 * kN * kN * 100.0 - srp_m_s2(kRadius, 1.0)) / e_x;
  CHECK(dark.hover->charge_to_mass_C_kg == Approx(dark_expected).epsilon(1e-12));
  CHECK(dark.hover->charge_to_mass_C_kg > 0.0);
  // A uniform field has no gradient: d2U/dx2 = -3N^2 - 2 mu/|x|^3 < 0, unstable along x.
  CHECK(sunlit.hover->d2U_dx2_s2 ==
        Approx(-3 * kN * kN - 2 * kMu / std::pow(40.0, 3)).epsilon(1e-12));
  CHECK_FALSE(sunlit.hover->stable_1d);
}

TEST_CASE("d2U/dx2 equals a central difference of grad U on a smooth (linear) field", "[hover]") {
  const AnalysisModel model = make_analysis_model(linear_field_campaign());
  const std::vector<HoverRow> rows = hover_curve(model, {-55.0, 110.0, 34});
  int checked = 0;
  for (const HoverRow& row : rows) {
    REQUIRE(row.hover);
    const double qm = row.hover->charge_to_mass_C_kg;
    // U_x = -(total static acceleration)_x at the hover Q/M, differenced with h = 1 cm. The
    // truncation error h^2/6 U_xxxx ~ 2 h^2/x^2 relative (gravity) is below 1e-7 for |x| > 15 m.
    const double h = 0.01;
    const auto u_x = [&](double x) {
      return evaluate_potential(model, qm, {x, 0.0, 0.0}).gradient_m_s2.x;
    };
    const double central = (u_x(row.x_m + h) - u_x(row.x_m - h)) / (2.0 * h);
    CHECK(row.hover->d2U_dx2_s2 == Approx(central).epsilon(1e-6));
    // And the closed form of eq. 46: -3N^2 - 2 mu/|x|^3 - (Q/M) dE_x/dx (da_p/dx = 0).
    const double closed = -3 * kN * kN - 2 * kMu / std::pow(std::fabs(row.x_m), 3) - qm * kGxx;
    CHECK(row.hover->d2U_dx2_s2 == Approx(closed).epsilon(1e-9));
    CHECK(row.e_x_V_m == Approx(kE0 + kGxx * row.x_m).epsilon(1e-12));
    CHECK(row.hover->stable_1d == (closed > 0.0));
    ++checked;
  }
  CHECK(checked > 25);
}

TEST_CASE("|Q/M| grows as A + B R^2 with the spacecraft radius (Table 3 radii)", "[hover]") {
  const CampaignSettings settings = campaign("default.toml");
  const AnalysisModel model = make_analysis_model(settings);
  const HoverCurveSettings range = default_hover_settings(model, 121);
  const std::vector<HoverRow> reference = hover_curve(model, range);
  // Study Table 3: reference 0.065 m, then 0.1 .. 10 m.
  const std::vector<double> radii = {0.065, 0.1, 0.25, 0.5, 0.75, 1.0, 2.0, 5.0, 7.5, 10.0};
  const auto curves =
      sweep_hover(model, kRadius, HoverSweepParameter::kRadius, radii, range, reference);
  REQUIRE(curves.size() == radii.size());
  const double r1 = radii.front(), r3 = radii.back();
  int checked = 0;
  for (size_t i = 0; i < reference.size(); ++i) {
    if (!reference[i].hover)
      continue;
    const auto qm = [&](size_t k) { return curves[k].rows[i].hover->charge_to_mass_C_kg; };
    CHECK(curves[0].qm_normalized[i].value() == 1.0);
    for (size_t k = 1; k + 1 < radii.size(); ++k) {
      const double r2 = radii[k];
      CHECK((qm(k) - qm(0)) / (qm(radii.size() - 1) - qm(0)) ==
            Approx((r2 * r2 - r1 * r1) / (r3 * r3 - r1 * r1)).epsilon(1e-10));
    }
    ++checked;
  }
  CHECK(checked > 50);
  for (const HoverSweepCurve& curve : curves) {
    CHECK(curve.mean_motion_rad_s == model.dynamics.frame.orbit.mean_motion_rad_s);
    CHECK(curve.srp_acceleration_m_s2 == Approx(srp_m_s2(curve.value, 1.0)).epsilon(1e-12));
  }
}

TEST_CASE("Heliocentric sweep: N^2 ~ d^-3 (Kepler), a_p ~ d^-2, field unchanged (Table 4)",
          "[hover]") {
  const AnalysisModel model = make_analysis_model(campaign("default.toml"));
  const HoverCurveSettings range = default_hover_settings(model, 121);
  const std::vector<HoverRow> reference = hover_curve(model, range);
  const auto curves = sweep_hover(model, kRadius, HoverSweepParameter::kDistance, {0.4, 1.0, 3.3},
                                  range, reference);
  // The campaign's own distance reproduces the campaign exactly.
  CHECK(curves[1].mean_motion_rad_s == model.dynamics.frame.orbit.mean_motion_rad_s);
  for (size_t i = 0; i < reference.size(); ++i) {
    if (reference[i].hover)
      CHECK(curves[1].rows[i].hover->charge_to_mass_C_kg ==
            reference[i].hover->charge_to_mass_C_kg);
  }
  for (size_t k : {size_t{0}, size_t{2}}) {
    const double d = curves[k].value;
    const double n = kN * std::pow(d, -1.5);
    CHECK(curves[k].mean_motion_rad_s == Approx(n).epsilon(1e-12));
    CHECK(curves[k].srp_acceleration_m_s2 == Approx(srp_m_s2(kRadius, d)).epsilon(1e-12));
    int checked = 0;
    for (size_t i = 0; i < reference.size(); ++i) {
      const HoverRow& row = curves[k].rows[i];
      if (!row.hover)
        continue;
      CHECK(row.e_x_V_m == reference[i].e_x_V_m);
      CHECK(row.hover->charge_to_mass_C_kg ==
            Approx(needed_m_s2(row.x_m, n, srp_m_s2(kRadius, d)) / row.e_x_V_m).epsilon(1e-12));
      ++checked;
    }
    CHECK(checked > 50);
  }
}

TEST_CASE("No Q/M is defined without a field or outside the field's domain", "[hover]") {
  // reference.toml without its field: E = 0 everywhere. The needed electric acceleration changes
  // sign at the Q = 0 dark-side equilibrium, the root of 3 N^2 x - mu/x^2 + a_p = 0 at 177.453 m.
  CampaignSettings no_field = campaign("reference.toml");
  no_field.field.source = FieldSourceChoice::kNone;
  const AnalysisModel bare = make_analysis_model(no_field);
  const std::vector<HoverRow> rows = hover_curve(bare, default_hover_settings(bare, 601));
  CHECK(rows.front().x_m == -300.0);
  CHECK(rows.back().x_m == 300.0);
  for (const HoverRow& row : rows) {
    CHECK_FALSE(row.hover);
    CHECK(std::fabs(row.x_m) > 14.0);
  }
  const auto above = std::find_if(rows.begin(), rows.end(), [](const HoverRow& r) {
    return r.x_m > 0.0 && r.needed_electric_acceleration_m_s2 < 0.0;
  });
  REQUIRE(above != rows.end());
  CHECK(above->x_m == 178.0);
  CHECK(std::prev(above)->needed_electric_acceleration_m_s2 > 0.0);

  const AnalysisModel gridded = make_analysis_model(campaign("default.toml"));
  const std::vector<HoverRow> wide = hover_curve(gridded, {-80.0, -40.0, 41});
  CHECK_FALSE(wide.front().inside_field_domain);
  CHECK_FALSE(wide.front().hover);
  CHECK(wide.back().hover);
}

TEST_CASE("The hover file: self-describing, sweeps as value x point arrays with their scales",
          "[hover]") {
  const CampaignSettings settings = campaign("default.toml");
  HoverReport report{settings, make_analysis_model(settings), {-60.0, -40.0, 21}, {}, {}};
  report.rows = hover_curve(report.model, report.range);
  report.sweeps.push_back({HoverSweepParameter::kRadius, kRadius,
                           sweep_hover(report.model, kRadius, HoverSweepParameter::kRadius,
                                       {0.065, 1.0, 2.0}, report.range, report.rows)});
  const testing::TempDir dir("hover-file");
  const std::string path = dir.file("hover.h5");
  write_hover_file(path, report);
  const h5::Handle file = h5::open_file_read(path);
  CHECK(h5::read_string_attribute(file, "format") == "eglider-hover");
  CHECK(h5::read_double_attribute(file, "field_synthetic") == 1.0);
  const h5::Handle qm = h5::open_dataset(file, "/hover/charge_to_mass_C_kg");
  CHECK(h5::read_string_attribute(qm, "units") == "C kg-1");
  const std::vector<double> values = h5::read_double_dataset(qm);
  REQUIRE(values.size() == 21);
  // x = -60 .. -57 lie outside the study grid (x >= -56 m): NaN there, the Q/M elsewhere.
  CHECK(std::isnan(values[0]));
  CHECK(values[18] == report.rows[18].hover->charge_to_mass_C_kg);
  const h5::Handle normalized = h5::open_dataset(file, "/hover/sweep_radius/qm_normalized");
  CHECK(h5::dataset_dims(normalized) == std::vector<hsize_t>{3, 21});
  const std::vector<double> ratios = h5::read_double_dataset(normalized);
  CHECK(ratios[18] == 1.0);  // the campaign's own radius
  CHECK(ratios[21 + 18] == *report.sweeps[0].curves[1].qm_normalized[18]);
  const h5::Handle radii = h5::open_dataset(file, "/hover/sweep_radius/radius_m");
  CHECK(h5::read_string_attribute(radii, "units") == "m");
  CHECK(h5::read_double_dataset(radii) == std::vector<double>{0.065, 1.0, 2.0});
}

TEST_CASE("Stable ranges never span the body", "[hover]") {
  const auto row = [](double x, bool stable) {
    HoverPoint p{-1e-5, stable ? 1e-7 : -1e-7, stable, {}};
    p.stability.stability = stable ? StabilityClass::kStable : StabilityClass::kUnstable;
    return HoverRow{x, 0.01, 1e-7, true, p};
  };
  const std::vector<HoverRow> rows = {row(-20, false), row(-18, true), row(-16, true),
                                      row(16, true),   row(18, false), row(20, true)};
  const auto ranges = stable_ranges_m(rows, true);
  REQUIRE(ranges.size() == 3);
  CHECK(ranges[0] == std::array<double, 2>{-18.0, -16.0});
  CHECK(ranges[1] == std::array<double, 2>{16.0, 16.0});
  CHECK(ranges[2] == std::array<double, 2>{20.0, 20.0});
}

}  // namespace
}  // namespace eglider
