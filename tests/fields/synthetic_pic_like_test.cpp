// pic-like: the PIC anchors it promises, E = -grad phi, smoothness across its internal edges.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "fields/synthetic/pic_like_model.h"

namespace eglider {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kRadius = 14.0;

double potential(const PicLikeModel& m, Vec3 r) {
  return m.evaluate(r).potential_V;
}

// On the sunlit axis, x = -(R + h).
double subsolar_potential(const PicLikeModel& m, double height_m) {
  return potential(m, {-(kRadius + height_m), 0.0, 0.0});
}

double golden_section_minimum(const PicLikeModel& m, double low, double high) {
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double a = low, b = high;
  while (b - a > 1e-9) {
    const double c = b - g * (b - a), d = a + g * (b - a);
    if (subsolar_potential(m, c) < subsolar_potential(m, d))
      b = d;
    else
      a = c;
  }
  return 0.5 * (a + b);
}

TEST_CASE("pic-like hits the surface potentials exactly", "[synthetic]") {
  const PicLikeModel model(nlohmann::json::object(), kRadius);
  CHECK(potential(model, {-kRadius, 0.0, 0.0}) == Approx(9.0).epsilon(1e-12));
  CHECK(potential(model, {kRadius, 0.0, 0.0}) == Approx(-43.0).epsilon(1e-12));
  // At the sub-solar point the screened part carries V_d and the sheath layer F(0) = c1 + c2;
  // V_d < 0: above the sheath the sunlit body looks negative, as a negative minimum requires.
  const SheathProfile& sheath = model.sheath_profile();
  CHECK(model.screened_dayside_potential_V() < 0.0);
  CHECK(model.screened_dayside_potential_V() + sheath.c1_V + sheath.c2_V ==
        Approx(9.0).epsilon(1e-12));
  CHECK(sheath.length_m == 1.38);
  const PicLikeModel other({{"sunlit_surface_potential_V", 5.0},
                            {"shadowed_surface_potential_V", -30.0},
                            {"wake_depth_V", 10.0}},
                           kRadius);
  CHECK(potential(other, {-kRadius, 0.0, 0.0}) == Approx(5.0).epsilon(1e-12));
  CHECK(potential(other, {kRadius, 0.0, 0.0}) == Approx(-30.0).epsilon(1e-12));
}

TEST_CASE("pic-like sheath has its potential minimum 2 m above the sub-solar point",
          "[synthetic]") {
  const PicLikeModel model(nlohmann::json::object(), kRadius);
  const double h = golden_section_minimum(model, 0.3, 8.0);
  CHECK(h == Approx(2.0).margin(0.05));
  CHECK(subsolar_potential(model, h) == Approx(-3.0).margin(1e-6));
  // E_x = d phi / dh on this axis: towards -x (away from the surface) below, +x above.
  CHECK(model.evaluate({-(kRadius + 1.9), 0.0, 0.0}).e_field_V_m.x < 0.0);
  CHECK(model.evaluate({-(kRadius + 2.1), 0.0, 0.0}).e_field_V_m.x > 0.0);
  // The profile is single-welled: monotonic below and above the minimum.
  for (double k = 0.05; k < 2.0; k += 0.05)
    CHECK(subsolar_potential(model, k) > subsolar_potential(model, k + 0.05));
  for (double k = 2.0; k < 150.0; k += 1.0)
    CHECK(subsolar_potential(model, k) < subsolar_potential(model, k + 1.0));

  const PicLikeModel moved({{"sheath_minimum_height_m", 1.5}, {"sheath_minimum_potential_V", -5.0}},
                           kRadius);
  const double h_moved = golden_section_minimum(moved, 0.3, 8.0);
  CHECK(h_moved == Approx(1.5).margin(0.05));
  CHECK(subsolar_potential(moved, h_moved) == Approx(-5.0).margin(1e-6));
}

TEST_CASE("pic-like relaxes to 0 V far from the body, wake included", "[synthetic]") {
  const PicLikeModel model(nlohmann::json::object(), kRadius);
  for (double r : {200.0, 300.0, 1000.0})
    for (double theta_deg : {0.0, 45.0, 90.0, 135.0, 178.0, 180.0}) {
      const double t = theta_deg * kPi / 180.0;
      const FieldPointValue v = model.evaluate({-r * std::cos(t), r * std::sin(t), 0.0});
      INFO("r = " << r << " m, theta = " << theta_deg << " deg");
      CHECK(std::fabs(v.potential_V) < 1e-5);
      CHECK(norm(v.e_field_V_m) < 1e-6);
    }
}

TEST_CASE("pic-like wake: more negative on the downstream axis than outside the Mach cone",
          "[synthetic]") {
  // At r = 80 m the screened part is ~0.02 V; the wake term is what separates the two points.
  const double r = 80.0, off_axis = 30.0 * kPi / 180.0;
  const Vec3 on_axis{r, 0.0, 0.0};
  const Vec3 outside{r * std::cos(off_axis), r * std::sin(off_axis), 0.0};
  REQUIRE(outside.y > kRadius + outside.x * std::tan(6.5 * kPi / 180.0));  // outside the cone
  const PicLikeModel model(nlohmann::json::object(), kRadius);
  CHECK(potential(model, on_axis) < potential(model, outside) - 0.1);
  const PicLikeModel no_wake({{"wake_depth_V", 0.0}}, kRadius);
  CHECK(std::fabs(potential(no_wake, on_axis) - potential(no_wake, outside)) < 0.05);
  // The wake fills in: the downstream-axis potential rises monotonically.
  for (double x = kRadius; x < 160.0; x += 2.0)
    CHECK(potential(model, {x, 0.0, 0.0}) < potential(model, {x + 2.0, 0.0, 0.0}));
}

// Fourth-order central differences: truncation ~h^4 phi^(5)/30, far below 1e-6 relative at
// h = 1e-3 m even for the l ~ 160 terminator terms; rounding ~eps |phi| / h ~ 1e-11 V/m.
Vec3 minus_gradient(const PicLikeModel& m, Vec3 r) {
  const double h = 1e-3;
  double g[3];
  for (int a = 0; a < 3; ++a) {
    Vec3 e{0.0, 0.0, 0.0};
    (a == 0 ? e.x : a == 1 ? e.y : e.z) = h;
    g[a] = -(8.0 * (potential(m, r + e) - potential(m, r - e)) -
             (potential(m, r + 2.0 * e) - potential(m, r - 2.0 * e))) /
           (12.0 * h);
  }
  return {g[0], g[1], g[2]};
}

void check_gradient(const PicLikeModel& m, Vec3 r) {
  const Vec3 e = m.evaluate(r).e_field_V_m;
  const Vec3 fd = minus_gradient(m, r);
  INFO("r = (" << r.x << ", " << r.y << ", " << r.z << ") m, |r| = " << norm(r));
  // 1e-6 relative, plus 1e-10 V/m for the far field where |E| itself is ~1e-9.
  CHECK(norm(fd - e) <= 1e-6 * norm(e) + 1e-10);
}

TEST_CASE("pic-like E = -grad phi at random points outside the body", "[synthetic]") {
  const PicLikeModel model(nlohmann::json::object(), kRadius);
  std::mt19937_64 rng(20210501);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_real_distribution<double> altitude(0.01, 1.0);
  for (int n = 0; n < 300; ++n) {
    Vec3 d{unit(rng), unit(rng), unit(rng)};
    d = (1.0 / norm(d)) * d;
    // Altitudes from 1 cm (the stencil spans 4 mm) to ~170 m, denser near the surface where the
    // sheath lives.
    const double a = altitude(rng);
    check_gradient(model, (kRadius + 0.01 + 170.0 * a * a * a) * d);
  }
  // Where the pieces join: the terminator blend, the wake cone and the wake's ends.
  for (double r : {14.5, 20.0, 45.0}) {
    for (double mu : {0.0005, 0.03, 0.0999, 0.1001, -0.02}) {
      const double s = std::sqrt(1.0 - mu * mu);
      check_gradient(model, {-r * mu, r * s * 0.6, r * s * 0.8});
    }
  }
  for (double x : {0.5, 13.9, 14.1, 30.0, 100.0, 149.0}) {
    const double rho_c = kRadius + x * std::tan(6.5 * kPi / 180.0);
    for (double f : {0.0, 0.5, 0.97, 1.03}) {
      const Vec3 r{x, f * rho_c, 0.3 * f};
      if (norm(r) > kRadius + 0.01)
        check_gradient(model, r);
    }
  }
}

// phi and E just either side of an internal surface of the model: a jump in phi or E (a C0 or
// C1 defect) would show as a difference of order the field itself.
void check_continuous(const PicLikeModel& m, Vec3 a, Vec3 b) {
  const FieldPointValue va = m.evaluate(a), vb = m.evaluate(b);
  INFO("between (" << a.x << ", " << a.y << ", " << a.z << ") and (" << b.x << ", " << b.y << ", "
                   << b.z << ")");
  // The points are 2e-7 m apart; |E| < 30 V/m and |grad E| < 1e3 V/m^2 bound honest changes.
  CHECK(std::fabs(va.potential_V - vb.potential_V) < 1e-5);
  CHECK(norm(va.e_field_V_m - vb.e_field_V_m) < 1e-3);
}

TEST_CASE("pic-like is smooth across the terminator and the wake edges", "[synthetic]") {
  const PicLikeModel model(nlohmann::json::object(), kRadius);
  const double eps = 1e-7, tan_alpha = std::tan(6.5 * kPi / 180.0);
  for (double r : {14.01, 16.0, 30.0}) {
    check_continuous(model, {-eps, r, 0.0}, {eps, r, 0.0});  // terminator plane
    check_continuous(model, {-0.1 * r - eps, std::sqrt(0.99) * r, 0.0},
                     {-0.1 * r + eps, std::sqrt(0.99) * r, 0.0});  // sheath blend edge
  }
  for (double x : {5.0, 40.0, 120.0}) {
    const double rho_c = kRadius + x * tan_alpha;
    check_continuous(model, {x, rho_c - eps, 0.0}, {x, rho_c + eps, 0.0});  // Mach cone
  }
  check_continuous(model, {150.0 - eps, 1.0, 0.0}, {150.0 + eps, 1.0, 0.0});      // wake end
  check_continuous(model, {kRadius - eps, 3.0, 0.0}, {kRadius + eps, 3.0, 0.0});  // end of ramp
}

}  // namespace
}  // namespace eglider
