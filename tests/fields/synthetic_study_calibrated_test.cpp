// study-calibrated: the anchors it promises (exact surface values, the sheath minimum, the
// dark-axis reversal), E = -grad phi against finite differences, smoothness across its internal
// edges, the far field, and one clear error per bad parameter. How well its analyses agree with
// the study: tests/analysis/study_validation_test.cpp.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <string>

#include "fields/synthetic/study_calibrated_model.h"
#include "host/base/errors.h"

namespace eglider {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kRadius = 14.0;

double potential(const StudyCalibratedModel& m, Vec3 r) {
  return m.evaluate(r).potential_V;
}

std::string error_of(const nlohmann::json& parameters) {
  try {
    StudyCalibratedModel model(parameters, kRadius);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST_CASE("study-calibrated hits the surface potentials exactly", "[synthetic]") {
  const StudyCalibratedModel model(nlohmann::json::object(), kRadius);
  // The PIC values of the study's Sec. III, exact by construction (the solve).
  CHECK(potential(model, {-kRadius, 0.0, 0.0}) == Approx(9.0).margin(1e-9));
  CHECK(potential(model, {kRadius, 0.0, 0.0}) == Approx(-43.0).margin(1e-9));
  const StudyCalibratedModel other(
      {{"sunlit_surface_potential_V", 6.0}, {"shadowed_surface_potential_V", -30.0}}, kRadius);
  CHECK(potential(other, {-kRadius, 0.0, 0.0}) == Approx(6.0).margin(1e-9));
  CHECK(potential(other, {kRadius, 0.0, 0.0}) == Approx(-30.0).margin(1e-9));
}

TEST_CASE("study-calibrated: the sub-solar minimum and the dark-axis reversal where asked",
          "[synthetic]") {
  const StudyCalibratedModel model({{"sheath_minimum_height_m", 2.5},
                                    {"sheath_minimum_potential_V", -13.0},
                                    {"dark_field_reversal_x_m", 100.0}},
                                   kRadius);
  const double h = 1e-4;
  const auto e_x = [&](double x) { return model.evaluate({x, 0.0, 0.0}).e_field_V_m.x; };
  // On the sunlit axis E_x = d phi/dr: negative below the minimum, positive above.
  CHECK(e_x(-(kRadius + 2.5 - h)) < 0.0);
  CHECK(e_x(-(kRadius + 2.5 + h)) > 0.0);
  CHECK(potential(model, {-(kRadius + 2.5), 0.0, 0.0}) == Approx(-13.0).margin(1e-9));
  // On the dark axis E_x < 0 up to the reversal, > 0 beyond: the potential's maximum.
  CHECK(e_x(100.0 - h) < 0.0);
  CHECK(e_x(100.0 + h) > 0.0);
  CHECK(std::fabs(e_x(100.0)) < 1e-12);
  CHECK(model.ion_focus_center_x_m() < 100.0);
}

TEST_CASE("study-calibrated relaxes to 0 V far from the body", "[synthetic]") {
  const StudyCalibratedModel model(nlohmann::json::object(), kRadius);
  // The extended field ends at 64 m with a 4 m fall-off; beyond the wake (150 m) and the focus
  // hump only exponentially small terms remain.
  for (double r : {250.0, 400.0}) {
    for (const Vec3& d : {Vec3{-1, 0, 0}, Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{0.6, 0, 0.8}}) {
      const FieldPointValue v = model.evaluate(r * d);
      CHECK(std::fabs(v.potential_V) < 1e-6);
      CHECK(norm(v.e_field_V_m) < 1e-7);
    }
  }
}

// Fourth-order central differences (as for pic-like): truncation far below 1e-6 relative at
// h = 1e-3 m; rounding ~eps |phi| / h ~ 1e-11 V/m.
Vec3 minus_gradient(const StudyCalibratedModel& m, Vec3 r) {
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

void check_gradient(const StudyCalibratedModel& m, Vec3 r) {
  const Vec3 e = m.evaluate(r).e_field_V_m;
  const Vec3 fd = minus_gradient(m, r);
  INFO("r = (" << r.x << ", " << r.y << ", " << r.z << ") m, |r| = " << norm(r));
  CHECK(norm(fd - e) <= 1e-6 * norm(e) + 1e-10);
}

TEST_CASE("study-calibrated E = -grad phi at random points outside the body", "[synthetic]") {
  const StudyCalibratedModel model(nlohmann::json::object(), kRadius);
  std::mt19937_64 rng(20211216);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_real_distribution<double> altitude(0.01, 1.0);
  for (int n = 0; n < 300; ++n) {
    Vec3 d{unit(rng), unit(rng), unit(rng)};
    d = (1.0 / norm(d)) * d;
    const double a = altitude(rng);
    check_gradient(model, (kRadius + 0.01 + 170.0 * a * a * a) * d);
  }
  // Through each shape term: the double layer (28 to 32 m altitude), the end of the extended
  // field (60 to 70 m from the centre), the focus hump and the wake's cone around it.
  for (double r : {42.0, 44.0, 46.0, 62.0, 64.0, 68.0}) {
    for (double mu : {1.0, 0.7, 0.05, -0.4}) {
      const double s = std::sqrt(1.0 - mu * mu);
      check_gradient(model, {-r * mu, r * s * 0.6, r * s * 0.8});
    }
  }
  for (double x : {95.0, 103.4, 105.35, 110.0, 120.0})
    for (double rho : {0.0, 3.0, 10.0, 25.0})
      check_gradient(model, {x, rho * 0.8, rho * 0.6});
}

void check_continuous(const StudyCalibratedModel& m, Vec3 a, Vec3 b) {
  const FieldPointValue va = m.evaluate(a), vb = m.evaluate(b);
  INFO("between (" << a.x << ", " << a.y << ", " << a.z << ") and (" << b.x << ", " << b.y << ", "
                   << b.z << ")");
  // The points are 2e-7 m apart; |E| < 70 V/m and |grad E| < 1e3 V/m^2 bound honest changes.
  CHECK(std::fabs(va.potential_V - vb.potential_V) < 2e-5);
  CHECK(norm(va.e_field_V_m - vb.e_field_V_m) < 1e-3);
}

TEST_CASE("study-calibrated is smooth across the terminator, the blend and the wake edges",
          "[synthetic]") {
  const StudyCalibratedModel model(nlohmann::json::object(), kRadius);
  const double eps = 1e-7, tan_alpha = std::tan(6.5 * kPi / 180.0);
  for (double r : {14.01, 16.0, 30.0, 44.0}) {
    check_continuous(model, {-eps, r, 0.0}, {eps, r, 0.0});  // terminator plane
    check_continuous(model, {-0.1 * r - eps, std::sqrt(0.99) * r, 0.0},
                     {-0.1 * r + eps, std::sqrt(0.99) * r, 0.0});  // sheath and layer blend
  }
  for (double x : {5.0, 40.0, 120.0}) {
    const double rho_c = kRadius + x * tan_alpha;
    check_continuous(model, {x, rho_c - eps, 0.0}, {x, rho_c + eps, 0.0});  // Mach cone
  }
  check_continuous(model, {150.0 - eps, 1.0, 0.0}, {150.0 + eps, 1.0, 0.0});  // wake end
}

TEST_CASE("study-calibrated refuses bad parameters with one line naming the parameter",
          "[synthetic]") {
  CHECK(error_of({{"extended_field", 0.2}}) ==
        "parameter 'extended_field' of model 'study-calibrated': unknown; did you mean "
        "'extended_field_V_m'?");
  CHECK(error_of({{"extended_field_falloff_m", 0.0}}) ==
        "parameter 'extended_field_falloff_m' of model 'study-calibrated': must be a number > 0 "
        "(got 0)");
  CHECK(error_of({{"dark_field_reversal_x_m", 10.0}}) ==
        "parameter 'dark_field_reversal_x_m' of model 'study-calibrated': must exceed the body "
        "radius (14 m; got 10 m)");
  CHECK(error_of({{"ion_focus_potential_V", 0.0}}) ==
        "parameter 'ion_focus_potential_V' of model 'study-calibrated': must be a number > 0 "
        "(got 0)");
  // A hump too weak to turn the rest of the field's slope at the reversal point.
  CHECK_THAT(error_of({{"ion_focus_potential_V", 0.01}, {"dark_field_reversal_x_m", 60.0}}),
             Catch::StartsWith("parameter 'ion_focus_potential_V' of model 'study-calibrated': "
                               "a hump of 0.01 V and ion_focus_length_m = 10 m is too weak"));
  // A double layer deep enough to turn the sub-solar slope negative above the minimum.
  CHECK_THAT(error_of({{"double_layer_step_V", 3.0}}),
             Catch::StartsWith("parameter 'sheath_minimum_potential_V' of model "
                               "'study-calibrated': with sheath_minimum_height_m = 2 m"));
  CHECK(error_of({}) == "no error");
}

}  // namespace
}  // namespace eglider
