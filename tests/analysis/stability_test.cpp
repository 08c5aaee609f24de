// Classification of equilibria against the closed-form cases of physics_refs.md section 6.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include "analysis/stability.h"
#include "kernels/physics/constants.h"

namespace eglider {
namespace {

const double kN = 2.0 * constants::kPi / (365.25 * constants::kSecondsPerDay);

Mat3 diagonal(double a, double b, double c) {
  Mat3 m{};
  m.m[0][0] = a;
  m.m[1][1] = b;
  m.m[2][2] = c;
  return m;
}

// |lambda| / N of the six eigenvalues, split into real and imaginary magnitudes, sorted.
std::vector<double> magnitudes_over_n(const StabilityResult& r, bool real_part) {
  std::vector<double> out;
  for (const auto& l : r.linear_eigenvalues_rad_s)
    out.push_back(std::abs(real_part ? l.real() : l.imag()) / kN);
  std::sort(out.begin(), out.end());
  return out;
}

TEST_CASE("Hill L2: saddle x center x center with the closed-form spectrum", "[stability]") {
  const double n2 = kN * kN;
  const StabilityResult r = classify_equilibrium(diagonal(-9 * n2, 3 * n2, 4 * n2), kN);
  CHECK(r.stability == StabilityClass::kUnstable);
  CHECK(r.mode_type == "saddle x center x center");
  CHECK(r.negative_curvatures == 1);
  // physics_refs.md section 6: +-2.5082868 real, +-2.0715942 i, +-2 i (in units of N), to 1e-7.
  const auto re = magnitudes_over_n(r, true);
  CHECK(re[5] == Approx(std::sqrt(1.0 + 2.0 * std::sqrt(7.0))).epsilon(1e-7));
  CHECK(re[5] == Approx(2.5082868).epsilon(1e-7));
  const auto im = magnitudes_over_n(r, false);
  CHECK(im[5] == Approx(2.0715942).epsilon(1e-7));
  CHECK(im[3] == Approx(2.0).epsilon(1e-7));
  CHECK(r.hessian_eigenvalues_s2[0] == Approx(-9 * n2).epsilon(1e-12));
}

TEST_CASE("Two negative curvatures held by Coriolis: gyroscopically stable", "[stability]") {
  const double n2 = kN * kN;
  const StabilityResult r = classify_equilibrium(diagonal(-0.5 * n2, -0.6 * n2, 1.0 * n2), kN);
  CHECK(r.stability == StabilityClass::kGyroscopicallyStable);
  CHECK(r.negative_curvatures == 2);
  CHECK(r.mode_type == "center x center x center");
  // physics_refs.md section 6: eig/N = +-0.327762 i, +-1.671099 i, +-1 i, all on the axis.
  const auto im = magnitudes_over_n(r, false);
  CHECK(im[0] == Approx(0.327762).epsilon(2e-6));
  CHECK(im[2] == Approx(1.0).epsilon(1e-7));
  CHECK(im[4] == Approx(1.671099).epsilon(1e-6));
  for (double re : magnitudes_over_n(r, true))
    CHECK(re < 1e-6);
}

TEST_CASE("Two negative curvatures too deep for Coriolis: unstable focus", "[stability]") {
  const double n2 = kN * kN;
  // In-plane b = H_xx + H_yy + 4N^2 = 2N^2 > 0, c = 4N^4 > 0 but b^2 = 4c: the border; with
  // H = diag(-1, -1, 1) N^2 b^2 = 4 < 4c = 4: complex Lambda, a focus.
  const StabilityResult r = classify_equilibrium(diagonal(-1.0 * n2, -1.1 * n2, n2), kN);
  CHECK(r.stability == StabilityClass::kUnstable);
  CHECK(r.mode_type == "focus x center");
}

TEST_CASE("A positive definite Hessian is stable whatever Coriolis does", "[stability]") {
  // Near the body |H| ~ 1e-7 s^-2 dwarfs N^2 = 4e-14: every mode a centre at sqrt(H_ii).
  const StabilityResult r = classify_equilibrium(diagonal(2e-7, 1e-8, 3e-9), kN);
  CHECK(r.stability == StabilityClass::kStable);
  CHECK(r.mode_type == "center x center x center");
  const auto im = magnitudes_over_n(r, false);
  CHECK(im[5] * kN == Approx(std::sqrt(2e-7)).epsilon(1e-6));
  // A rotated repeated spectrum stays a centre (no spurious focus from a double root).
  Mat3 spherical = diagonal(1e-7, 1e-7, 1e-7);
  CHECK(classify_equilibrium(spherical, kN).mode_type == "center x center x center");
}

TEST_CASE("One negative curvature near the body is a saddle", "[stability]") {
  const StabilityResult r = classify_equilibrium(diagonal(2e-7, -1e-9, 3e-9), kN);
  CHECK(r.stability == StabilityClass::kUnstable);
  CHECK(r.mode_type == "saddle x center x center");
  CHECK(stable_along_x(diagonal(2e-7, -1e-9, 3e-9)));
  CHECK_FALSE(stable_along_x(diagonal(-2e-7, 1e-9, 3e-9)));
}

}  // namespace
}  // namespace eglider
