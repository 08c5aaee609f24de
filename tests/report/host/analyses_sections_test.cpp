// The report's analysis sections from real analysis files made here by eglider's own commands
// (zvc, equilibria, hover --sweep, a basin run) on a campaign whose answers have closed forms: a
// uniform field E_x, point-mass gravity, no SRP. On the sub-solar line U = -mu/|x| - 3/2 N^2 x^2
// - (Q/M) E_x x, so the one equilibrium in the box is the root of mu/x^2 + 3 N^2 x = -(Q/M) E_x
// (x < 0), unstable along x (d2U/dx2 = -2 mu/|x|^3 - 3 N^2 < 0), and the hover ratio over a
// distance sweep is |3 N(d)^2 x + mu/x^2| / |3 N^2 x + mu/x^2| with N(d) = N d^(-3/2).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "analysis/analysis_model.h"
#include "analysis/report/report_analyses.h"
#include "analysis/report/report_page.h"
#include "host/base/hdf5.h"
#include "host/cli/equilibria_command.h"
#include "host/cli/hover_command.h"
#include "host/cli/run_command.h"
#include "host/cli/zvc_command.h"
#include "tests/report/xml_check.h"
#include "tests/support/campaign_fixture.h"
#include "tests/support/temp_dir.h"

namespace eglider {
namespace {

constexpr double kMu = 0.0017;                      // m^3/s^2
constexpr double kBodyRadius = 14.0;                // m
constexpr double kQm = -1e-5;                       // C/kg
constexpr double kEx = 0.101768;                    // V/m
const double kN = 2.0 * M_PI / (365.25 * 86400.0);  // rad/s, period_days = 365.25

testing::CampaignToml analyses_campaign() {
  return testing::CampaignToml::minimal()
      .set("campaign", {{"name", "analyses-test"}, {"seed", 1}, {"backend", "cpu"}})
      .set("orbit", {{"model", "cw"}, {"period_days", 365.25}})
      .replace_section(
          "spacecraft",
          {{"mass", 1.33}, {"radius", 0.065}, {"charge_to_mass", -1e-5}, {"srp", "none"}})
      .set("field", {{"source", "uniform"}, {"uniform", {0.101768, 0.0, 0.0}}})
      .set("initial", "position", {-40.0, 0.0, 0.0})
      .set("propagation", {{"integrator", "rk4"},
                           {"step", 10.0},
                           {"duration", 600.0},
                           {"escape_distance", 10000.0}})
      .set("hold", {{"center", {-40.0, 0.0, 0.0}}, {"radius", 10.0}});
}

// A 6 x 6 basin 60 m wide centred at x = -30 m: pixel centres every 10 m from (-55, -25) to
// (-5, 25), so (-5, +-5) lie inside the body.
testing::CampaignToml basin_campaign() {
  return analyses_campaign()
      .set("campaign", "kind", "basin")
      .set("basin", {{"plane", "xy"},
                     {"center", {-30.0, 0.0, 0.0}},
                     {"half_width", {30.0, 30.0}},
                     {"resolution", {6, 6}},
                     {"capture_radius", 2.0}});
}

// The equilibrium on the sub-solar line, by bisection of mu/x^2 + 3 N^2 x + (Q/M) E_x on the
// sunward side, where it decreases with |x|.
double equilibrium_x_m() {
  const auto f = [](double x) { return kMu / (x * x) + 3.0 * kN * kN * x + kQm * kEx; };
  double near = -kBodyRadius, far = -300.0;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (near + far);
    (f(mid) > 0.0 ? near : far) = mid;
  }
  return 0.5 * (near + far);
}

struct AnalysisFiles {
  testing::TempDir dir{"eglider-analyses"};
  std::string campaign = dir.file("campaign.toml");
  std::string zvc = dir.file("zvc.h5");
  std::string equilibria = dir.file("equilibria.h5");
  std::string hover = dir.file("hover.h5");
  std::string basin = dir.file("basin.h5");

  AnalysisFiles() { analyses_campaign().write_to(campaign); }

  void make_zvc() {
    ZvcOptions o;
    o.campaign_path = campaign;
    o.qm = "-1e-5";
    o.extent = "-80,80,-60,60";
    o.resolution = "33,25";  // nodes every 5 m
    o.backend = "cpu";
    o.out = zvc;
    REQUIRE(run_zvc_command(o) == 0);
  }
  void make_equilibria() {
    EquilibriaOptions o;
    o.campaign_path = campaign;
    o.qm = "-1e-5";
    o.out = equilibria;
    REQUIRE(run_equilibria_command(o) == 0);
  }
  void make_hover() {
    HoverOptions o;
    o.campaign_path = campaign;
    o.from_m = -60.0;
    o.to_m = -20.0;
    o.points = 5;
    o.sweeps = {"distance_au=1,2"};
    o.out = hover;
    REQUIRE(run_hover_command(o) == 0);
  }
  void make_basin() {
    RunOptions o;
    o.campaign_path = basin_campaign().write_to(dir.file("basin.toml"));
    o.backend = "cpu";
    o.out = basin;
    o.quiet = true;
    o.no_report = true;
    REQUIRE(run_run_command(o) == 0);
  }
};

const ReportSection& only_section(const std::vector<ReportSection>& sections, const char* id) {
  REQUIRE(sections.size() == 1);
  REQUIRE(sections[0].id == id);
  return sections[0];
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

std::size_t count_of(const std::string& text, const std::string& part) {
  std::size_t n = 0;
  for (std::size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) {
    ++n;
  }
  return n;
}

// Sections are inlined into a polyglot page: their markup must balance on its own.
void check_markup(const ReportSection& section) {
  CHECK(testing::tag_balance_errors("<div>" + section.html + "</div>") == "");
}

TEST_CASE("The zero-velocity section draws the map, its curve and the equilibrium", "[report]") {
  AnalysisFiles files;
  files.make_zvc();
  const ReportSection zvc = only_section(analysis_sections({files.zvc}, ""), "zvc");
  check_markup(zvc);
  CHECK(count_of(zvc.html, "<svg") == 1);
  CHECK(contains(zvc.html, "U [m²/s²]"));  // the colour bar
  CHECK(contains(zvc.html, "2U = C through each equilibrium"));
  CHECK(contains(zvc.html, "stable (0)"));
  CHECK(contains(zvc.html, "gyroscopically stable (0)"));
  CHECK(contains(zvc.html, "unstable (1)"));
  CHECK(contains(zvc.html, "asteroid (R = 14 m)"));
  CHECK(contains(zvc.html,
                 "Jacobi convention: U(r) = -mu/r - N^2/2 (3x^2 - z^2) + (Q/M) phi_e(r) - a_p . r "
                 "(study eq. 37), RIC frame; Jacobi integral C = |v|^2 + 2U, motion confined to "
                 "2U(r) &lt;= C"));

  const auto& map = zvc.numbers["maps"][0];
  CHECK(map["resolution"][0] == 33);
  CHECK(map["resolution"][1] == 25);
  REQUIRE(map["equilibria_count"] == 1);
  const double x = equilibrium_x_m();
  const auto& e = map["equilibria"][0];
  CHECK(e["position_m"][0].get<double>() == Approx(x).margin(1e-6));
  CHECK(e["class"] == "unstable");
  // C = 2U there, U = -mu/|x| - 3/2 N^2 x^2 + (Q/M) phi with phi = -E_x x.
  const double u = -kMu / std::abs(x) - 1.5 * kN * kN * x * x - kQm * kEx * x;
  CHECK(e["jacobi_C_m2_s2"].get<double>() == Approx(2.0 * u).epsilon(1e-9));
  CHECK(map["zero_velocity_levels_U_m2_s2"][0].get<double>() == Approx(u).epsilon(1e-9));
  // The asteroid's radius from the equilibrium's altitude, exactly the campaign's.
  CHECK(map["body_radius_m"].get<double>() == Approx(kBodyRadius).epsilon(1e-12));
  // Nodes every 5 m from (-80, -60): those strictly inside the 14 m sphere are masked.
  long long inside = 0;
  for (int j = 0; j < 25; ++j) {
    for (int i = 0; i < 33; ++i) {
      inside += std::hypot(-80.0 + 5.0 * i, -60.0 + 5.0 * j) < kBodyRadius;
    }
  }
  CHECK(inside == 21);
  CHECK(map["pixels_shown_inside_body"] == inside);
  // Bands rise in equal steps and the convention is carried to report.json.
  const auto& levels = map["band_levels_m2_s2"];
  REQUIRE(levels.size() >= 3);
  CHECK(levels[2].get<double>() - levels[1].get<double>() ==
        Approx(levels[1].get<double>() - levels[0].get<double>()).epsilon(1e-9));
  CHECK(map["convention"] == kPotentialConvention);
}

TEST_CASE("The equilibria section tables and draws the one equilibrium", "[report]") {
  AnalysisFiles files;
  files.make_equilibria();
  const ReportSection eq = only_section(analysis_sections({files.equilibria}, ""), "equilibria");
  check_markup(eq);
  CHECK(count_of(eq.html, "<svg") == 2);  // x-y and y-z projections
  CHECK(contains(eq.html, "unstable (1)"));
  CHECK(contains(eq.html, "saddle x center x center"));
  CHECK(contains(eq.html, "motion confined to 2U(r) &lt;= C"));
  const auto& table = eq.numbers["tables"][0];
  REQUIRE(table["count"] == 1);
  CHECK(table["count_stable"] == 0);
  CHECK(table["count_unstable"] == 1);
  const double x = equilibrium_x_m();
  const auto& e = table["equilibria"][0];
  CHECK(e["position_m"][0].get<double>() == Approx(x).margin(1e-6));
  CHECK(e["position_m"][1].get<double>() == Approx(0.0).margin(1e-9));
  CHECK(e["altitude_m"].get<double>() == Approx(std::abs(x) - kBodyRadius).margin(1e-6));
  CHECK(e["stable_1d"] == false);
  // H on the axis: xx = -2 mu/|x|^3 - 3 N^2, yy = mu/|x|^3, zz = mu/|x|^3 + N^2; ascending.
  const double r3 = std::pow(std::abs(x), 3);
  const auto& h = e["hessian_eigenvalues_s2"];
  CHECK(h[0].get<double>() == Approx(-2.0 * kMu / r3 - 3.0 * kN * kN).epsilon(1e-6));
  CHECK(h[1].get<double>() == Approx(kMu / r3).epsilon(1e-6));
  CHECK(h[2].get<double>() == Approx(kMu / r3 + kN * kN).epsilon(1e-6));
  CHECK(contains(eq.html, "1 equilibria, 0 stable, 0 gyroscopically stable, 1 unstable"));
}

TEST_CASE("The hover and sweep sections follow the closed-form hover condition", "[report]") {
  AnalysisFiles files;
  files.make_hover();
  const std::vector<ReportSection> sections = analysis_sections({files.hover}, "");
  REQUIRE(sections.size() == 2);
  const ReportSection& hover = sections[0];
  const ReportSection& sweeps = sections[1];
  CHECK(hover.id == "hover");
  CHECK(sweeps.id == "sweeps");
  check_markup(hover);
  check_markup(sweeps);

  CHECK(count_of(hover.html, "<svg") == 2);  // Q/M and d2U/dx2
  CHECK(contains(hover.html, "unstable (5)"));
  CHECK(contains(hover.html, "stable (0)"));
  CHECK(contains(hover.html, "d²U/dx² ≤ 0: unstable in 1-D (5)"));
  // Every point hovers (E_x is never zero) and none is stable: d2U/dx2 < 0 on the whole axis.
  const auto& curve = hover.numbers["curves"][0];
  CHECK(curve["points"] == 5);
  CHECK(curve["points_defined"] == 5);
  CHECK(curve["points_unstable"] == 5);
  CHECK(curve["stable_ranges_1d_m"].empty());
  CHECK(curve["stable_ranges_3d_m"].empty());
  CHECK(contains(hover.html, "in 1-D (d²U/dx² &gt; 0) none; in 3-D (class stable) none."));

  CHECK(count_of(sweeps.html, "<svg") == 1);
  CHECK(contains(sweeps.html, "d = 1 AU (campaign)"));
  CHECK(contains(sweeps.html, "d = 2 AU"));
  CHECK(contains(sweeps.html, "the plasma field (E and phi unchanged"));  // held fixed
  const auto& sweep = sweeps.numbers["files"][0]["sweeps"][0];
  CHECK(sweep["parameter"] == "distance_au");
  CHECK(sweep["campaign_value"] == 1.0);
  double lo = INFINITY, hi = 0.0;
  for (int i = 0; i < 5; ++i) {
    const double x = -60.0 + 10.0 * i;
    const double g = kMu / (x * x);
    const double ratio = std::abs(3.0 * kN * kN / 8.0 * x + g) / std::abs(3.0 * kN * kN * x + g);
    lo = std::min(lo, ratio);
    hi = std::max(hi, ratio);
  }
  const auto& at_2au = sweep["curves"][1];
  CHECK(at_2au["value"] == 2.0);
  CHECK(at_2au["mean_motion_rad_s"].get<double>() == Approx(kN / std::pow(2.0, 1.5)).epsilon(1e-9));
  CHECK(at_2au["qm_normalized_min"].get<double>() == Approx(lo).epsilon(1e-12));
  CHECK(at_2au["qm_normalized_max"].get<double>() == Approx(hi).epsilon(1e-12));
  CHECK(sweep["curves"][0]["qm_normalized_min"].get<double>() == Approx(1.0).epsilon(1e-15));
}

TEST_CASE("The basin section counts every class of the map", "[report]") {
  AnalysisFiles files;
  files.make_basin();
  // The basin is read from the report's results file, or given as an analysis file.
  const ReportSection basin = only_section(analysis_sections({}, files.basin), "basin");
  CHECK(only_section(analysis_sections({files.basin}, ""), "basin").numbers == basin.numbers);
  check_markup(basin);
  CHECK(count_of(basin.html, "<svg") == 2);  // classes and hold time
  for (const char* name :
       {"held (", "impact (", "escape (", "captured (", "other (", "failed (", "inside body ("}) {
    CHECK(contains(basin.html, name));
  }
  CHECK(contains(basin.html, "hold sphere (r = 10 m)"));
  CHECK(contains(basin.html, "asteroid (R = 14 m)"));
  CHECK(contains(basin.html, "hold time [h]"));

  // Recount the class image itself: the section reads the file's class_counts.
  h5::Handle file = h5::open_file_read(files.basin);
  h5::Handle image = h5::open_dataset(file, "basin/class");
  long long recount[7] = {0, 0, 0, 0, 0, 0, 0};
  for (double c : h5::read_double_dataset(image)) {
    ++recount[static_cast<int>(c)];
  }
  const auto& map = basin.numbers["maps"][0];
  const char* names[7] = {"held", "impact", "escape", "captured", "other", "failed", "inside_body"};
  for (int k = 0; k < 7; ++k) {
    CHECK(map["class_counts"][names[k]] == recount[k]);
  }
  CHECK(map["pixels"] == 36);
  // Pixel centres (-5, +-5) are the only ones within 14 m of the centre.
  CHECK(map["class_counts"]["inside_body"] == 2);
  CHECK(map["hold_radius_m"] == 10.0);
  CHECK(map["duration_s"] == 600.0);
}

TEST_CASE("A report with every analysis is one well-formed page with their numbers", "[report]") {
  AnalysisFiles files;
  files.make_zvc();
  files.make_equilibria();
  files.make_hover();
  files.make_basin();
  const WrittenReport report = write_report(files.basin, {files.zvc, files.equilibria, files.hover},
                                            files.dir.file("report.html"));
  std::ifstream in(report.html_path);
  const std::string html((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (const char* id : {"zvc", "equilibria", "hover", "sweeps", "basin"}) {
    CHECK(contains(html, std::string("<section id=\"") + id + "\""));
    CHECK(report.json.contains(id));
  }
  CHECK(report.json["basin"]["maps"][0]["pixels"] == 36);
  CHECK(report.json["equilibria"]["tables"][0]["count"] == 1);
  const std::string page = html.substr(html.find("<html"));
  CHECK(testing::tag_balance_errors(page) == "");
  if (testing::have_xmllint()) {
    CHECK(testing::xmllint_errors(html) == "");
  }
}

}  // namespace
}  // namespace eglider
