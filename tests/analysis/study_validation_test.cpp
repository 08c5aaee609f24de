// eglider's analyses on the default campaign's field (SYNTHETIC study-calibrated on the study's
// 1.4 m quarter grid, trilinear E as the campaign names) against every quantitative statement of
// the study's results (Bechini et al., JSR 2021, Sec. IV), one test per row of docs/validation.md.
// The references are the study's own numbers, which it reads off figures and writes in prose
// ("about", "of the order of", "at about 42 meters"), so the tolerances are that coarse: they say
// how each was chosen. Nothing here is a number eglider printed.
//
// One reading is used throughout: a collinear equilibrium within one PIC cell (1.4 m, the study's
// mesh, which equals its photoelectron Debye length) of a sign change of E_x is one the study's
// mesh cannot resolve ("The mesh must be excessively fine to detect these points", Sec. IV.A).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "analysis/equilibria.h"
#include "analysis/hover_curve.h"
#include "host/model/campaign_loader.h"
#include "host/model/field_interpolation.h"

namespace eglider {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kMu = 0.0017;          // m^3/s^2 (Table 2)
constexpr double kBodyRadius = 14.0;    // m (Table 2)
constexpr double kMass = 1.33;          // kg (Table 1)
constexpr double kCell = 1.4;           // m, the study's PIC mesh (Sec. III)
constexpr double kMicrocoulomb = 1e-6;  // C
const double kN = 2.0 * kPi / (365.25 * 86400.0);

// Cannonball SRP at 1 AU (study eq. 25, Table 1 optics) for a sphere of radius R, m/s^2.
double srp_m_s2(double radius_m) {
  return 1361.0 / 299792458.0 * kPi * radius_m * radius_m * (0.43 + 13.0 / 9.0 * 0.43 + 0.14) /
         kMass;
}

double qm_of_charge(double charge_uC) {
  return charge_uC * kMicrocoulomb / kMass;
}

const AnalysisModel& default_model() {
  // As the analysis commands resolve it: tricubic-phi unless the campaign names a scheme.
  static const AnalysisModel model = make_analysis_model(with_analysis_interpolation(
      load_campaign_file(EGLIDER_SOURCE_DIR "/campaigns/default.toml"), std::nullopt));
  return model;
}

// `eglider hover campaigns/default.toml`: 241 rows from -56 to 112 m, 0.7 m apart.
const std::vector<HoverRow>& default_rows() {
  static const std::vector<HoverRow> rows =
      hover_curve(default_model(), default_hover_settings(default_model(), 241));
  return rows;
}

double e_x(double x) {
  return evaluate_potential(default_model(), 0.0, {x, 0.0, 0.0}).e_field_V_m.x;
}

// The sign change of E_x on the grid between a and b (E_x(a) and E_x(b) of opposite signs).
double e_x_zero(double a, double b) {
  const bool a_negative = e_x(a) < 0.0;
  REQUIRE(a_negative != (e_x(b) < 0.0));
  for (int i = 0; i < 100; ++i) {
    const double mid = 0.5 * (a + b);
    ((e_x(mid) < 0.0) == a_negative ? a : b) = mid;
  }
  return 0.5 * (a + b);
}

// The sub-solar sheath minimum (E_x < 0 below it, > 0 above) and the dark-axis reversal.
double sunlit_zero_x() {
  return e_x_zero(-kBodyRadius - 0.01, -kBodyRadius - 5.0);
}
double dark_zero_x() {
  return e_x_zero(90.0, 110.0);
}

std::vector<Equilibrium> collinear_equilibria(double qm) {
  EquilibriumSearchSettings settings;
  settings.region_m = default_analysis_region_m(default_model());
  std::vector<Equilibrium> found = find_equilibria(default_model(), qm, settings);
  found.erase(
      std::remove_if(found.begin(), found.end(), [](const Equilibrium& e) { return !e.collinear; }),
      found.end());
  return found;
}

// Where consecutive rows' Q/M change sign (a zero or a pole of Q/M), on the dark side.
std::vector<double> dark_sign_changes(const std::vector<HoverRow>& rows) {
  std::vector<double> at;
  for (size_t i = 1; i < rows.size(); ++i) {
    const HoverRow &a = rows[i - 1], &b = rows[i];
    if (a.x_m > kBodyRadius && a.hover && b.hover &&
        (a.hover->charge_to_mass_C_kg < 0.0) != (b.hover->charge_to_mass_C_kg < 0.0))
      at.push_back(0.5 * (a.x_m + b.x_m));
  }
  return at;
}

std::vector<HoverRow> rows_at_radius(double radius_m) {
  const AnalysisModel model = with_spacecraft_radius(default_model(), 0.065, radius_m);
  return hover_curve(model, default_hover_settings(model, 241));
}

TEST_CASE("Study: the photoelectron sheath scale is the nominal Debye length, 1.38 m", "[study]") {
  // Sec. III: n_ph0 = 64 cm^-3 at T_ph = 2.2 eV; lambda = sqrt(eps0 T / (n e)), T in volts.
  const double lambda = std::sqrt(8.8541878128e-12 * 2.2 / (64e6 * 1.602176634e-19));
  CHECK(lambda == Approx(1.378).epsilon(1e-3));
  const FieldMetadata& meta = default_model().field.data->metadata;
  // The study quotes 1.38 m (Fig. 11) and 1.4 m (Sec. III): to its 3 digits.
  CHECK(meta.plasma_parameters.at("photoelectron_debye_length_m").get<double>() ==
        Approx(lambda).epsilon(5e-3));
  // Fig. 11's sheath line at 1.38 m altitude separates the positive hover charges below from the
  // negative ones above, and Sec. IV.A puts the E_x inversion at "about 2 meters": on the study
  // grid the inversion lies between the line and 2 m plus half a cell.
  const double altitude = -sunlit_zero_x() - kBodyRadius;
  CHECK(altitude >= 1.38);
  CHECK(altitude <= 2.0 + 0.5 * kCell);
}

TEST_CASE("Study: surface potentials about +9 V sunlit and -43 V shadowed", "[study]") {
  // Sec. III ("about +9 V ... about -43 V"), integers: half a volt. Both are grid nodes.
  CHECK(evaluate_potential(default_model(), 0.0, {-kBodyRadius, 0.0, 0.0}).potential_V ==
        Approx(9.0).margin(0.5));
  CHECK(evaluate_potential(default_model(), 0.0, {kBodyRadius, 0.0, 0.0}).potential_V ==
        Approx(-43.0).margin(0.5));
}

TEST_CASE("Study: stable sunlit hovering only in a narrow band at about 42 m", "[study]") {
  // Sec. IV.B, Fig. 11: "Only a few points of stable hovering over the sunlit face exist. These
  // points are at about 42 meters". Fig. 11 shows the negative hover charges (above the sheath);
  // "a few points" and "about 42": the band must hold x = -42 m and lie within 4 m of it.
  std::vector<double> stable;
  for (const HoverRow& row : default_rows())
    if (row.x_m < -kBodyRadius && row.hover && row.hover->charge_to_mass_C_kg < 0.0 &&
        row.hover->stable_1d)
      stable.push_back(row.x_m);
  INFO("stable sunlit rows: " << stable.size());
  REQUIRE(stable.size() >= 2);
  CHECK(std::find(stable.begin(), stable.end(), -42.0) != stable.end());
  for (double x : stable) {
    INFO("stable at x = " << x);
    CHECK(x >= -46.0);
    CHECK(x <= -38.0);
  }
}

TEST_CASE("Study: sunlit hovering needs Q/M of the order of 1e-5 C/kg", "[study]") {
  // Sec. IV.B: "the Q/M ratio required for the hovering over the sunlit face is of the order of
  // 1e-5 C/Kg". At x = -42 m (the stable band): half a decade either way. Over the whole sunlit
  // face above the sheath (one cell above the inversion): within a decade.
  const std::vector<HoverRow> at = hover_curve(default_model(), {-42.0, -41.0, 2});
  REQUIRE(at[0].hover);
  const double qm = at[0].hover->charge_to_mass_C_kg;
  CHECK(qm < 0.0);
  CHECK(std::fabs(qm) >= 1e-5 / std::sqrt(10.0));
  CHECK(std::fabs(qm) <= 1e-5 * std::sqrt(10.0));
  const double top = sunlit_zero_x() - kCell;
  int checked = 0;
  for (const HoverRow& row : default_rows()) {
    if (row.x_m >= top || !row.hover)
      continue;
    INFO("x = " << row.x_m);
    CHECK(std::fabs(row.hover->charge_to_mass_C_kg) >= 1e-6);
    CHECK(std::fabs(row.hover->charge_to_mass_C_kg) <= 1e-4);
    ++checked;
  }
  CHECK(checked > 40);
}

TEST_CASE("Study: sunlit collinear equilibria at -5 and -10 uC move in as Q falls, none at -25",
          "[study]") {
  // Sec. IV.A, Figs. 9-10: collinear sunlit equilibria for Q = -5 and -10 uC, closer to the
  // surface for the larger |Q|, until they disappear at Q = -25 uC. Resolvable: more than one
  // cell above the sheath's E_x inversion (see the top of this file).
  const double top = sunlit_zero_x() - kCell;
  const auto outermost_sunlit = [&](double charge_uC) -> std::optional<double> {
    std::optional<double> x;
    for (const Equilibrium& e : collinear_equilibria(qm_of_charge(charge_uC)))
      if (e.position_m.x < top && (!x || e.position_m.x < *x))
        x = e.position_m.x;
    return x;
  };
  const std::optional<double> five = outermost_sunlit(-5.0), ten = outermost_sunlit(-10.0);
  REQUIRE(five);
  REQUIRE(ten);
  CHECK(*ten > *five);  // closer to the surface
  CHECK_FALSE(outermost_sunlit(-25.0));
  // The -25 uC point does exist, in the photoelectron layer, where the study's mesh cannot see it.
  bool in_layer = false;
  for (const Equilibrium& e : collinear_equilibria(qm_of_charge(-25.0)))
    in_layer = in_layer || (e.position_m.x < 0.0 && e.position_m.x >= top);
  CHECK(in_layer);
}

TEST_CASE("Study: the dark-side hover charge changes sign near 105 m, E_x turning positive",
          "[study]") {
  // Sec. IV.B, Fig. 14: "for R_SC = 0.065 the transition happens at about 105 meters ... due to
  // the Electric field x-component that becomes positive". Read off a figure: two cells, 2.8 m.
  const std::vector<double> changes = dark_sign_changes(default_rows());
  REQUIRE(changes.size() == 1);
  CHECK(changes[0] == Approx(105.0).margin(2.0 * kCell));
  const double zero = dark_zero_x();
  CHECK(zero == Approx(105.0).margin(2.0 * kCell));
  CHECK(e_x(zero - 5.0) < 0.0);
  CHECK(e_x(std::min(zero + 5.0, 111.9)) > 0.0);
}

TEST_CASE("Study: with R_SC = 0.5 m the dark-side sign change moves to about 25 m", "[study]") {
  // Fig. 14: "for R_SC = 0.5 meters the transition happens at about 25 meters", and a second
  // one near 105 m. The first is where SRP balances gravity (E_x < 0 there), sqrt(mu/a_p) with
  // tides negligible: 23.1 m. "about 25", read off a figure: 5 m.
  const double balance = std::sqrt(kMu / srp_m_s2(0.5));
  CHECK(balance == Approx(23.07).epsilon(1e-3));
  const std::vector<double> changes = dark_sign_changes(rows_at_radius(0.5));
  REQUIRE(changes.size() == 2);
  CHECK(changes[0] == Approx(25.0).margin(5.0));
  CHECK(changes[0] == Approx(balance).margin(0.5 * 0.7));  // half a row of the 0.7 m curve
  CHECK(changes[1] == Approx(105.0).margin(2.0 * kCell));
}

TEST_CASE("Study: for R_SC above 1 m the dark-side hover charge is positive near the body",
          "[study]") {
  // Fig. 14: "For a radius higher than 1 meter, the Q/M needed for the hovering on the dark side
  // is positive for regions close to the asteroid". Table 3's 2 m and 5 m spheres: positive from
  // the surface out to the E_x reversal.
  const double zero = dark_zero_x();
  for (double radius : {2.0, 5.0}) {
    int checked = 0;
    for (const HoverRow& row : rows_at_radius(radius)) {
      if (row.x_m <= kBodyRadius || row.x_m >= zero - kCell || !row.hover)
        continue;
      INFO("R_SC = " << radius << " m, x = " << row.x_m);
      CHECK(row.hover->charge_to_mass_C_kg > 0.0);
      ++checked;
    }
    CHECK(checked > 100);
  }
}

TEST_CASE("Study: below the sheath the hover charge is positive, up to values like 2.4e-3 C/kg",
          "[study]") {
  // Sec. IV.B: below the photoelectron sheath the points "are located at values even equal to
  // Q/M = 0.0024 C/Kg". E_x vanishes at the inversion, so Q/M grows without bound toward it and
  // any value is reached by some sample close enough: what is testable is that the branch is
  // positive from the surface up and reaches 2.4e-3 C/kg only right under the inversion (within
  // 10 cm), far above its values near the surface.
  const double zero = sunlit_zero_x();
  int checked = 0;
  for (const HoverRow& row : default_rows()) {
    if (row.x_m >= -kBodyRadius || row.x_m <= zero || !row.hover)
      continue;
    INFO("x = " << row.x_m);
    CHECK(row.hover->charge_to_mass_C_kg > 0.0);
    ++checked;
  }
  CHECK(checked >= 2);
  const auto qm_at = [](double x) {
    const std::vector<HoverRow> rows = hover_curve(default_model(), {x, x + 1e-3, 2});
    REQUIRE(rows[0].hover);
    return rows[0].hover->charge_to_mass_C_kg;
  };
  // 0.1 m up: just clear of the impact sphere (body radius plus the spacecraft's 0.065 m).
  CHECK(qm_at(-kBodyRadius - 0.1) < 2.4e-4);
  CHECK(qm_at(zero + 0.1) < 2.4e-3);
  CHECK(qm_at(zero + 1e-4) > 2.4e-3);
}

TEST_CASE("Study: with Q = 0 a single equilibrium near the body, on the dark side", "[study]") {
  // Sec. IV.A, Case 1, Fig. 7: "Only one equilibrium point exists in proximity of the asteroid on
  // the dark side", where SRP and the tidal term balance gravity: 3 N^2 x - mu/x^2 + a_p = 0.
  const AnalysisModel model =
      make_analysis_model(load_campaign_file(EGLIDER_SOURCE_DIR "/campaigns/reference.toml"));
  EquilibriumSearchSettings box;
  box.region_m = {-300.0, 300.0, -300.0, 300.0, -300.0, 300.0};
  const std::vector<Equilibrium> found = find_equilibria(model, 0.0, box);
  REQUIRE(found.size() == 1);
  double lo = kBodyRadius, hi = 300.0;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (3.0 * kN * kN * mid - kMu / (mid * mid) + srp_m_s2(0.065) < 0.0 ? lo : hi) = mid;
  }
  CHECK(found[0].position_m.x == Approx(0.5 * (lo + hi)).epsilon(1e-9));
  CHECK(found[0].collinear);
}

TEST_CASE("Study: positive Q, collinear dark-side equilibria at 105-110 m, gone by 75 uC",
          "[study]") {
  // Sec. IV.A, Case 2, Fig. 8: for Q = 15 and 25 uC "at least one collinear equilibrium position
  // on the dark side, far from the surface at about 105 - 110 meters"; they "disappear ... if
  // the level of charge reaches high values, in this case, higher than 50 uC" (Fig. 8 shows
  // 75 uC). "about 105 - 110": one cell either side. Gone: not resolvable, within one cell of
  // the E_x reversal (see the top of this file).
  const double zero = dark_zero_x();
  const auto resolvable_dark = [&](double charge_uC) {
    std::vector<double> x;
    for (const Equilibrium& e : collinear_equilibria(qm_of_charge(charge_uC)))
      if (e.position_m.x > zero + kCell)
        x.push_back(e.position_m.x);
    return x;
  };
  for (double charge : {15.0, 25.0}) {
    INFO("Q = " << charge << " uC");
    const std::vector<double> x = resolvable_dark(charge);
    REQUIRE(x.size() == 1);
    CHECK(x[0] >= 105.0 - kCell);
    CHECK(x[0] <= 110.0 + kCell);
  }
  CHECK(resolvable_dark(75.0).empty());
  bool behind_reversal = false;  // it is there, pressed against the reversal
  for (const Equilibrium& e : collinear_equilibria(qm_of_charge(75.0)))
    behind_reversal = behind_reversal || (e.position_m.x > zero && e.position_m.x <= zero + kCell);
  CHECK(behind_reversal);
}

TEST_CASE("Study: positive Q, sunlit collinear equilibria below about 2 m", "[study]") {
  // Sec. IV.A, Case 2: the analyses on y = z = 0 "confirm the presence of these equilibrium
  // points at an altitude below about 2 meters (altitude at which the electrostatic potential
  // has a minimum)". For the Fig. 8 charges: below the inversion, and within half a cell of 2 m.
  const double inversion = -sunlit_zero_x() - kBodyRadius;
  for (double charge : {15.0, 25.0}) {
    INFO("Q = " << charge << " uC");
    int below = 0;
    for (const Equilibrium& e : collinear_equilibria(qm_of_charge(charge))) {
      if (e.position_m.x > 0.0)
        continue;
      CHECK(e.altitude_m < inversion);
      CHECK(e.altitude_m == Approx(2.0).margin(0.5 * kCell));
      ++below;
    }
    CHECK(below == 1);
  }
}

}  // namespace
}  // namespace eglider
