// The equilibrium search against closed forms: the study's Q = 0 dark-side point, the Hill points
// (physics_refs.md section 6), the trace identity of H on a screened field, and the search's own
// promises (residuals, the body, thread count).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>

#include "analysis/equilibria.h"
#include "fields/synthetic/synthetic_registry.h"
#include "host/model/campaign_loader.h"
#include "tests/support/campaign_fixture.h"

namespace eglider {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kMu = 0.0017;  // m^3/s^2, the study's asteroid
constexpr double kBodyRadius = 14.0;
const double kN = 2.0 * kPi / (365.25 * 86400.0);  // rad/s, the study's 365.25-day period

// Cannonball SRP of the study's spacecraft at 1 AU (study eq. 25, Tables 1-2), m/s^2.
double study_srp_acceleration() {
  const double radius = 0.065, mass = 1.33, c_abs = 0.14, c_spec = 0.43, c_diff = 0.43;
  return 1361.0 / 299792458.0 * kPi * radius * radius * (c_spec + 13.0 / 9.0 * c_diff + c_abs) /
         mass;
}

// The root of an increasing f in [lo, hi], by bisection.
double bisect(const std::function<double(double)>& f, double lo, double hi) {
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (f(mid) < 0.0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

double component(Vec3 v, int axis) {
  return axis == 0 ? v.x : axis == 1 ? v.y : v.z;
}

std::vector<Equilibrium> search(const AnalysisModel& model, double qm, int threads = 0) {
  EquilibriumSearchSettings settings;
  settings.region_m = default_analysis_region_m(model);
  settings.threads = threads;
  return find_equilibria(model, qm, settings);
}

AnalysisModel model_of(const testing::CampaignToml& campaign) {
  return make_analysis_model(parse_campaign_toml(campaign.str(), "equilibria_test.toml"));
}

// The study's asteroid and spacecraft (Tables 1-2) at 365.25 days per orbit.
testing::CampaignToml study_campaign() {
  return testing::CampaignToml::minimal()
      .set("orbit", "period_days", 365.25)
      .set("initial", "position", {-30.0, 0.0, 0.0})
      .set("propagation", "duration", 3600.0);
}

// The study's spacecraft without SRP, so without its optical coefficients.
testing::CampaignToml without_srp(testing::CampaignToml campaign) {
  campaign.replace_section("spacecraft", {{"mass", 1.33}, {"radius", 0.065}, {"srp", "none"}});
  return campaign;
}

TEST_CASE("Q = 0 dark-side equilibrium of the reference case", "[equilibria]") {
  // reference.toml carries the study grid (x up to 112 m); with Q/M = 0 the field does not enter
  // U, so the search covers the 300 m box beyond the grid's edge (the study's Fig. 7 point).
  const AnalysisModel model = make_analysis_model(
      load_campaign_file(std::string(EGLIDER_SOURCE_DIR) + "/campaigns/reference.toml"));
  REQUIRE(model.field.data);
  EquilibriumSearchSettings box;
  box.region_m = {-300.0, 300.0, -300.0, 300.0, -300.0, 300.0};
  const std::vector<Equilibrium> found = find_equilibria(model, 0.0, box);
  // In the 300 m box gravity, tides and a_p along x balance only on +x (the study's point).
  REQUIRE(found.size() == 1);
  const Equilibrium& e = found[0];
  const double a_p = study_srp_acceleration();
  const double x =
      bisect([&](double s) { return 3.0 * kN * kN * s - kMu / (s * s) + a_p; }, kBodyRadius, 300.0);
  // Reference: the scalar root (177.4525 m); the search converges |grad U| to 1e-10 of the
  // gravity term, which moves x by ~1e-8 m: 1e-9 relative is well above that.
  CHECK(x == Approx(177.4525).epsilon(1e-6));
  CHECK(e.position_m.x == Approx(x).epsilon(1e-9));
  CHECK(e.position_m.y == 0.0);  // snapped: U is even in y and z (the grid is mirrored)
  CHECK(e.position_m.z == 0.0);
  CHECK(e.collinear);
  CHECK(e.altitude_m == Approx(x - kBodyRadius).epsilon(1e-9));
  // H_xx = -2 mu/x^3 - 3 N^2 < 0 (the study's unstable point), H_yy = mu/x^3, H_zz = mu/x^3 + N^2.
  CHECK(e.hessian_s2.m[0][0] == Approx(-2.0 * kMu / (x * x * x) - 3.0 * kN * kN).epsilon(1e-8));
  CHECK(e.hessian_s2.m[2][2] == Approx(kMu / (x * x * x) + kN * kN).epsilon(1e-8));
  CHECK_FALSE(e.stable_1d);
  CHECK(e.stability.stability == StabilityClass::kUnstable);
  CHECK(e.stability.mode_type == "saddle x center x center");
}

TEST_CASE("Hill L1 and L2 without field or SRP, and nothing else", "[equilibria]") {
  // No period: N from Kepler's third law at 1 AU, as physics_refs.md section 6 quotes the Hill
  // radius (mu/(3 N^2))^(1/3) = 2426.968 m. GM_sun and the AU are the IAU nominal values.
  const AnalysisModel model = model_of(without_srp(study_campaign()).remove_section("orbit"));
  const double n = std::sqrt(1.32712440018e20 / std::pow(1.495978707e11, 3));
  const double hill = std::cbrt(kMu / (3.0 * n * n));
  CHECK(hill == Approx(2426.968).epsilon(1e-6));
  EquilibriumSearchSettings settings;
  settings.region_m = {-3000.0, 3000.0, -3000.0, 3000.0, -3000.0, 3000.0};
  const std::vector<Equilibrium> found = find_equilibria(model, 0.0, settings);
  REQUIRE(found.size() == 2);
  for (int i = 0; i < 2; ++i) {
    const Equilibrium& e = found[i];
    INFO("equilibrium " << i << " at x = " << e.position_m.x);
    // Converged to 1e-10 of the tidal term: the position to ~1e-7 m, far below 1e-9 relative.
    CHECK(e.position_m.x == Approx(i == 0 ? -hill : hill).epsilon(1e-9));
    CHECK(e.position_m.y == 0.0);
    CHECK(e.position_m.z == 0.0);
    CHECK(e.stability.stability == StabilityClass::kUnstable);
    CHECK(e.stability.mode_type == "saddle x center x center");
    // H = diag(-9, 3, 4) N^2 at the Hill points (physics_refs.md section 6).
    CHECK(e.stability.hessian_eigenvalues_s2[0] == Approx(-9.0 * n * n).epsilon(1e-7));
    CHECK(e.stability.hessian_eigenvalues_s2[2] == Approx(4.0 * n * n).epsilon(1e-7));
  }
}

// The debye-sphere field (two-term profile) on a fine full grid along the sub-solar line from x0
// to x1, 1 m across; E and phi stored at the nodes.
testing::CampaignToml debye_campaign(double x0_m, double x1_m, double spacing_m) {
  return study_campaign().set("field",
                              {{"source", "synthetic"},
                               {"model", "debye-sphere"},
                               {"parameters", testing::TomlValue::table({{"profile", "two-term"}})},
                               {"grid", "full"},
                               {"grid_extent", {x0_m, x1_m, -0.5, 0.5, -0.5, 0.5}},
                               {"grid_spacing", spacing_m}});
}

TEST_CASE("Trace identity tr H = -2 N^2 + (Q/M) lap phi on the debye-sphere field",
          "[equilibria]") {
  const double h = 0.025;  // grid spacing, m
  const auto phi_model =
      make_synthetic_model("debye-sphere", {{"profile", "two-term"}}, kBodyRadius);
  const double lambda = 12.17;  // the model's default Debye length, m
  const auto phi = [&](Vec3 r) { return phi_model->evaluate(r).potential_V; };
  const auto e_field = [&](Vec3 r) { return phi_model->evaluate(r).e_field_V_m; };
  // A day-side point with Q > 0 and a night-side point with Q < 0, each on a fine grid around
  // where a coarse (0.5 m) search puts it: x = -20.91 m and 28.42 m.
  struct Case {
    double qm, x0, x1;
  };
  for (const Case c : {Case{1e-5, -22.0, -20.0}, Case{-3e-6, 27.5, 29.5}}) {
    const double qm = c.qm;
    const std::vector<Equilibrium> found = search(model_of(debye_campaign(c.x0, c.x1, h)), qm);
    REQUIRE(found.size() == 1);
    for (const Equilibrium& e : found) {
      const Vec3 r = e.position_m;
      INFO("qm = " << qm << ", equilibrium at " << r.x << ", " << r.y << ", " << r.z);
      const Mat3& hm = e.hessian_s2;
      const double trace = hm.m[0][0] + hm.m[1][1] + hm.m[2][2];
      // lap phi by second central differences of the analytic model (step 1 mm: truncation
      // ~1e-7 relative, rounding ~1e-9 relative), cross-checked against DH: lap phi = phi/lambda^2.
      const double d = 1e-3;
      const Vec3 axes[3] = {{d, 0, 0}, {0, d, 0}, {0, 0, d}};
      double laplacian = 0.0, e_curvature = 0.0;
      for (int a = 0; a < 3; ++a) {
        laplacian += (phi(r + axes[a]) - 2.0 * phi(r) + phi(r - axes[a])) / (d * d);
        // |d2 E_a / dx_a^2| for the interpolation error bound below (step 1 cm).
        const Vec3 step = 10.0 * axes[a];
        const auto e_a = [&](Vec3 s) { return component(e_field(s), a); };
        e_curvature += std::abs(e_a(r + step) - 2.0 * e_a(r) + e_a(r - step)) / dot(step, step);
      }
      CHECK(laplacian == Approx(phi(r) / (lambda * lambda)).epsilon(1e-5));
      const double expected = -2.0 * kN * kN + qm * laplacian;
      // H uses the gradient of the trilinear interpolant of E: at a fraction f of a cell its
      // d/dx_a errs by (f - 1/2) h d2E_a/dx_a^2 + O(h^2), at most h/2 sum |d2E_a/dx_a^2| to
      // leading order; the tolerance is twice that.
      const double tolerance = std::abs(qm) * h * e_curvature;
      CHECK(std::abs(trace - expected) <= tolerance);
      // Measured: 1.9e-2 relative on the day side (43 % of the tolerance), 1e-4 on the night side.
      CHECK(tolerance < 0.05 * std::abs(expected));  // the bound is tight enough to mean something
    }
  }
}

TEST_CASE("Every reported root converged, none inside the body or outside the field",
          "[equilibria]") {
  const AnalysisModel model = make_analysis_model(
      load_campaign_file(std::string(EGLIDER_SOURCE_DIR) + "/campaigns/default.toml"));
  // The default campaign's hover charge at x = -42 m (campaigns/default.toml, from eglider hover
  // on its field): an input here; what is checked is the search's own promise below.
  const double qm = -5.05072e-6;
  const std::vector<Equilibrium> found = search(model, qm);
  REQUIRE(!found.empty());
  const double a_p = study_srp_acceleration();
  for (const Equilibrium& e : found) {
    const Vec3 r = e.position_m;
    INFO("equilibrium at " << r.x << ", " << r.y << ", " << r.z);
    const PotentialPoint p = evaluate_potential(model, qm, r);
    // The largest single acceleration term: gravity, tides, the electric force or SRP.
    const double scale = std::max({kMu / dot(r, r), kN * kN * std::hypot(3.0 * r.x, r.z),
                                   std::abs(qm) * norm(p.e_field_V_m), a_p});
    CHECK(norm(p.gradient_m_s2) <= 1e-10 * scale);
    CHECK(norm(r) > kBodyRadius);
    CHECK(p.inside_field_domain);
  }
  // The point that Q/M was computed for (eq. 43 at x = -42 m) is among them, on the axis, and
  // stable along x (the study's test) there.
  const auto sunlit = std::find_if(found.begin(), found.end(), [](const Equilibrium& e) {
    return e.collinear && std::abs(e.position_m.x + 42.0) < 0.5;
  });
  REQUIRE(sunlit != found.end());
  CHECK(sunlit->stable_1d);
}

TEST_CASE("A root the field would put inside the body is not reported", "[equilibria]") {
  // A uniform E = 1 V/m along x and no SRP: on +x, -mu/x^2 + (Q/M) E + 3 N^2 x = 0. Q/M = mu/r0^2
  // puts the root near x = r0; the far root where tides balance (Q/M) E lies beyond 100 km.
  const AnalysisModel model =
      model_of(without_srp(study_campaign())
                   .set("field", {{"source", "uniform"}, {"uniform", {1.0, 0.0, 0.0}}}));
  CHECK(search(model, kMu / (10.0 * 10.0)).empty());  // the root at ~10 m < R = 14 m
  const double qm = kMu / (20.0 * 20.0);
  const std::vector<Equilibrium> found = search(model, qm);
  REQUIRE(found.size() == 1);
  const double x =
      bisect([&](double s) { return -kMu / (s * s) + qm + 3.0 * kN * kN * s; }, 15.0, 300.0);
  CHECK(found[0].position_m.x == Approx(x).epsilon(1e-9));
  // An energy maximum along x (gravity's curvature) and stable across: unstable.
  CHECK(found[0].stability.stability == StabilityClass::kUnstable);
}

TEST_CASE("The thread count does not change the result", "[equilibria]") {
  const AnalysisModel model = make_analysis_model(
      load_campaign_file(std::string(EGLIDER_SOURCE_DIR) + "/campaigns/default.toml"));
  // The default campaign's hover charge (campaigns/default.toml): many roots, off-axis rings
  // among them, so the seed order matters.
  const std::vector<Equilibrium> one = search(model, -5.05072e-6, 1);
  const std::vector<Equilibrium> four = search(model, -5.05072e-6, 4);
  REQUIRE(one.size() == four.size());
  REQUIRE(one.size() > 2);
  for (size_t i = 0; i < one.size(); ++i) {
    CHECK(one[i].position_m.x == four[i].position_m.x);
    CHECK(one[i].position_m.y == four[i].position_m.y);
    CHECK(one[i].position_m.z == four[i].position_m.z);
    CHECK(one[i].stability.stability == four[i].stability.stability);
  }
}

}  // namespace
}  // namespace eglider

TEST_CASE("A wider search region gets proportionally more seeds, up to the cap", "[equilibria]") {
  const std::array<double, 6> reference{-300, 300, -300, 300, -300, 300};  // 600 m: 25 m apart
  CHECK(eglider::seeds_per_axis_for(reference, reference, 24) == 24);
  CHECK(eglider::seeds_per_axis_for({-600, 600, -10, 10, -10, 10}, reference, 24) == 48);
  CHECK(eglider::seeds_per_axis_for({-10, 10, -10, 10, -10, 10}, reference, 24) == 24);
  CHECK(eglider::seeds_per_axis_for({-1e5, 1e5, -10, 10, -10, 10}, reference, 24) ==
        eglider::kMaxSeedsPerAxis);
  CHECK(eglider::seed_spacing_m({-600, 600, -10, 10, -10, 10}, 48) == Approx(25.0).epsilon(1e-15));
}
