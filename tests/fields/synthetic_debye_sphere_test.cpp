// debye-sphere: the physics_refs.md section 2 table, the vacuum limit, the PDE, and the surface
// profile coefficients.
#include <catch2/catch.hpp>

#include <cmath>

#include "fields/synthetic/debye_sphere_model.h"
#include "fields/synthetic/surface_profiles.h"

namespace eglider {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kRadius = 14.0;
const Vec3 kSun{-1.0, 0.0, 0.0};

// A point at distance r and angle theta from the sub-solar direction, at azimuth phi about it.
Vec3 spherical_point(double r, double theta_deg, double azimuth_deg) {
  const double t = theta_deg * kPi / 180.0, a = azimuth_deg * kPi / 180.0;
  return {-r * std::cos(t), r * std::sin(t) * std::cos(a), r * std::sin(t) * std::sin(a)};
}

struct SphericalE {
  double radial, theta, off_meridian;
};

// E_r along r_hat, E_theta along theta_hat = (mu r_hat - s_hat)/sin(theta) (towards the night
// side), and what is left (must vanish by axisymmetry).
SphericalE spherical_components(Vec3 r, Vec3 e) {
  const Vec3 r_hat = (1.0 / norm(r)) * r;
  const double mu = dot(r_hat, kSun);
  const double e_r = dot(e, r_hat);
  const Vec3 transverse = e - e_r * r_hat;
  const double sin_theta = std::sqrt(std::fmax(0.0, 1.0 - mu * mu));
  if (sin_theta < 1e-12)
    return {e_r, 0.0, norm(transverse)};
  const Vec3 theta_hat = (1.0 / sin_theta) * (mu * r_hat - kSun);
  const double e_theta = dot(e, theta_hat);
  return {e_r, e_theta, norm(transverse - e_theta * theta_hat)};
}

TEST_CASE("debye-sphere two-term mode reproduces the physics_refs section 2 table", "[synthetic]") {
  // dh2.py (scipy spherical_kn): a_0 = -17 V, a_1 = 26 V, R = 14 m.
  const DebyeSphereModel model({{"profile", "two-term"},
                                {"dayside_potential_V", 9.0},
                                {"nightside_potential_V", -43.0},
                                {"debye_length_m", 12.166643536652101}},
                               kRadius);
  REQUIRE(model.coefficients().size() == 2);
  CHECK(model.coefficients()[0] == -17.0);
  CHECK(model.coefficients()[1] == 26.0);
  struct Row {
    double r, theta, phi, e_r, e_theta;
  };
  const Row rows[] = {{14, 0, 9.0000000000, 2.2460959821, 0},
                      {14, 90, -17.0000000000, -2.6115486446, 1.8571428571},
                      {14, 180, -43.0000000000, -7.4691932713, 0},
                      {20, 60, -2.4851538038, -0.2380775825, 0.4141472328},
                      {20, 120, -12.0494744568, -1.6832830819, 0.4141472328},
                      {30, 45, -0.3976774432, -0.0292829315, 0.0577355884},
                      {50, 180, -0.4981508351, -0.0518903395, 0}};
  for (const Row& row : rows) {
    for (double azimuth : {0.0, 37.0, 90.0, 200.0}) {
      const Vec3 r = spherical_point(row.r, row.theta, azimuth);
      const FieldPointValue v = model.evaluate(r);
      const SphericalE e = spherical_components(r, v.e_field_V_m);
      INFO("r = " << row.r << " m, theta = " << row.theta << " deg, azimuth = " << azimuth);
      // The table has 10 decimals: 1e-8 relative is above its rounding for every entry.
      CHECK(v.potential_V == Approx(row.phi).epsilon(1e-8).margin(1e-10));
      CHECK(e.radial == Approx(row.e_r).epsilon(1e-8).margin(1e-10));
      CHECK(e.theta == Approx(row.e_theta).epsilon(1e-8).margin(1e-10));
      CHECK(e.off_meridian == Approx(0.0).margin(1e-12));
    }
  }
}

// Independent reference: the vacuum solution sum a_l (R/r)^(l+1) P_l(mu) with std::legendre.
double vacuum_potential(const std::vector<double>& a, Vec3 r) {
  const double d = norm(r), mu = dot((1.0 / d) * r, kSun);
  double phi = 0.0;
  for (std::size_t l = 0; l < a.size(); ++l)
    phi += a[l] * std::pow(kRadius / d, static_cast<double>(l) + 1.0) *
           std::legendre(static_cast<unsigned>(l), mu);
  return phi;
}

TEST_CASE("debye-sphere tends to the vacuum solution (R/r)^(l+1) as the Debye length grows",
          "[synthetic]") {
  // Corrections are O(r / lambda) ~ 1e-7 at lambda = 1e9 m.
  for (int l_max : {1, 9}) {
    const DebyeSphereModel model({{"profile", "step"}, {"l_max", l_max}, {"debye_length_m", 1e9}},
                                 kRadius);
    for (Vec3 r : {spherical_point(14.0, 30.0, 0.0), spherical_point(20.0, 100.0, 45.0),
                   spherical_point(35.0, 170.0, 10.0)}) {
      CHECK(model.evaluate(r).potential_V ==
            Approx(vacuum_potential(model.coefficients(), r)).epsilon(1e-6));
    }
  }
  SECTION("degree 2000 at r/lambda ~ 1e-5: the k_l ratios neither overflow nor lose accuracy") {
    // k_2000(x) ~ 3999!!/x^2001 overflows any double; the ratio recurrence must not.
    const DebyeSphereModel model({{"profile", "step"}, {"l_max", 2000}, {"debye_length_m", 1e6}},
                                 kRadius);
    const Vec3 r = spherical_point(14.5, 60.0, 0.0);
    const double phi = model.evaluate(r).potential_V;
    REQUIRE(std::isfinite(phi));
    CHECK(phi == Approx(vacuum_potential(model.coefficients(), r)).epsilon(1e-5));
  }
}

TEST_CASE("debye-sphere satisfies lap(phi) = phi / lambda^2 outside the body", "[synthetic]") {
  const double lambda = 12.17;
  const DebyeSphereModel model(nlohmann::json::object(), kRadius);  // tanh profile, l_max 160
  const double h = 2e-3;
  for (Vec3 r : {spherical_point(15.0, 20.0, 0.0), spherical_point(18.0, 88.0, 30.0),
                 spherical_point(25.0, 140.0, 70.0), spherical_point(40.0, 95.0, 0.0)}) {
    const auto phi = [&](Vec3 p) { return model.evaluate(p).potential_V; };
    double laplacian = 0.0;
    for (Vec3 e : {Vec3{h, 0, 0}, Vec3{0, h, 0}, Vec3{0, 0, h}})
      laplacian += (phi(r + e) - 2.0 * phi(r) + phi(r - e)) / (h * h);
    // Truncation ~h^2 phi''''/12 and rounding ~4 eps |phi| / h^2 keep the residual below 2e-6
    // of phi / lambda^2 at these points (measured); tolerance 2e-5 relative, 1e-7 V/m^2 absolute.
    INFO("r = (" << r.x << ", " << r.y << ", " << r.z << ")");
    CHECK(laplacian == Approx(phi(r) / (lambda * lambda)).epsilon(2e-5).margin(1e-7));
  }
}

TEST_CASE("Surface profile coefficients", "[synthetic]") {
  SECTION("step (9, -43): a_0 = -17, odd a_l = 26 [P_{l-1}(0) - P_{l+1}(0)], even ones vanish") {
    const std::vector<double> a = step_coefficients(9.0, -43.0, 8);
    CHECK(a[0] == Approx(-17.0).epsilon(1e-15));
    CHECK(a[1] == Approx(39.0).epsilon(1e-15));
    CHECK(a[3] == Approx(-22.75).epsilon(1e-15));
    CHECK(a[5] == Approx(17.875).epsilon(1e-15));
    CHECK(a[7] == Approx(-15.234375).epsilon(1e-15));
    for (int l : {2, 4, 6, 8})
      CHECK(a[l] == 0.0);
  }
  SECTION("tanh: exact at the poles, close to the profile elsewhere, odd apart from a_0") {
    const double width = 0.05;
    const std::vector<double> a = tanh_coefficients(9.0, -43.0, width, 160);
    const auto series = [&](double mu) {
      double s = 0.0;
      for (std::size_t l = 0; l < a.size(); ++l)
        s += a[l] * std::legendre(static_cast<unsigned>(l), mu);
      return s;
    };
    CHECK(series(1.0) == Approx(9.0).epsilon(1e-12));
    CHECK(series(-1.0) == Approx(-43.0).epsilon(1e-12));
    CHECK(a[0] == Approx(-17.0).epsilon(1e-12));
    for (int l = 2; l <= 160; l += 2)
      CHECK(a[l] == Approx(0.0).margin(1e-11));
    // Truncation at l = 160 leaves ripples of at most 0.17 mV (measured over mu in [-1, 1]).
    for (double mu : {0.9, 0.5, 0.2, 0.1, 0.05, 0.0, -0.03, -0.3, -0.8})
      CHECK(series(mu) == Approx(tanh_profile(mu, 9.0, -43.0, width)).margin(1e-3));
  }
}

TEST_CASE("debye-sphere follows the body-interior convention", "[synthetic]") {
  const DebyeSphereModel model(nlohmann::json::object(), kRadius);
  const Vec3 inside = spherical_point(7.0, 60.0, 20.0);
  const FieldPointValue v = model.evaluate(inside);
  CHECK(v.e_field_V_m.x == 0.0);
  CHECK(v.e_field_V_m.y == 0.0);
  CHECK(v.e_field_V_m.z == 0.0);
  CHECK(v.potential_V == Approx(model.evaluate(2.0 * inside).potential_V).epsilon(1e-13));
  CHECK(model.evaluate({0.0, 0.0, 0.0}).potential_V == Approx(0.5 * (9.0 - 43.0)));
}

}  // namespace
}  // namespace eglider
