// The Hill (Lagrange L1/L2) points of the CW problem with point-mass gravity (physics_refs.md
// section 6): the total acceleration vanishes at rest at r = (mu / (3 N^2))^(1/3) on the x axis,
// and the linearisation there has the closed-form spectrum of section 6.
#include <catch2/catch.hpp>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <complex>
#include <vector>

#include "tests/physics/physics_test_support.h"

namespace eglider {
namespace {

using test::report;

constexpr double kMu = 0.0017;
constexpr double kN = test::kMeanMotion1Au;

TranslationalState rhs_at(const TranslationalRhs<NoField>& rhs, const TranslationalState& s) {
  return rhs(0.0, s);
}

TEST_CASE("Total acceleration vanishes at the Hill points", "[hill][gravity][cw]") {
  const double r_hill = std::cbrt(kMu / (3.0 * kN * kN));
  // physics_refs.md section 6: 2426.968 m (printed to 1 mm).
  CHECK(r_hill == Approx(2426.968).margin(5e-4));
  const TranslationalRhs<NoField> rhs{test::cw_model(kN, kMu), {}};
  const double gravity_scale = kMu / (r_hill * r_hill);  // 2.9e-10 m/s^2
  for (double sign : {1.0, -1.0}) {
    const TranslationalState at_rest = make_translational_state({sign * r_hill, 0.0, 0.0}, {});
    const Vec3 a = velocity_m_s(rhs_at(rhs, at_rest));
    report("[hill] x = %+.3f m: |a| = %.3e m/s^2 (gravity alone %.3e)", sign * r_hill, norm(a),
           gravity_scale);
    // -mu/r^2 + 3 N^2 r cancels: two terms of 2.9e-10 differ by rounding, 1e-13 relative.
    CHECK(norm(a) < 1e-13 * gravity_scale);
    // Not a trivial zero: 1% farther out the tide wins (outward), 1% closer gravity wins. The
    // linearised net is d/dr(3N^2 r - mu/r^2) dr = 9 N^2 dr = 3 (mu/r^2) (dr/r).
    for (double frac : {0.01, -0.01}) {
      const TranslationalState off =
          make_translational_state({sign * r_hill * (1.0 + frac), 0.0, 0.0}, {});
      const double a_radial = sign * velocity_m_s(rhs_at(rhs, off)).x;
      CHECK(a_radial == Approx(3.0 * gravity_scale * frac).epsilon(0.03));
    }
  }
}

TEST_CASE("Linearisation at the Hill point has the closed-form spectrum", "[hill][cw]") {
  const double r_hill = std::cbrt(kMu / (3.0 * kN * kN));
  const TranslationalRhs<NoField> rhs{test::cw_model(kN, kMu), {}};
  const TranslationalState eq = make_translational_state({r_hill, 0.0, 0.0}, {});
  // Jacobian of the full 6-D right-hand side by central differences: steps 1e-3 m (the
  // potential varies on the scale r = 2.4 km, truncation (h/r)^2 ~ 2e-13) and 1e-9 m/s (the
  // velocity dependence is linear).
  Eigen::Matrix<double, 6, 6> jac;
  for (int j = 0; j < 6; ++j) {
    const double h = j < 3 ? 1e-3 : 1e-9;
    TranslationalState plus = eq, minus = eq;
    plus.y[j] += h;
    minus.y[j] -= h;
    const TranslationalState fp = rhs_at(rhs, plus), fm = rhs_at(rhs, minus);
    for (int i = 0; i < 6; ++i)
      jac(i, j) = (fp.y[i] - fm.y[i]) / (2.0 * h);
  }
  const Eigen::EigenSolver<Eigen::Matrix<double, 6, 6>> solver(jac / kN);
  REQUIRE(solver.info() == Eigen::Success);
  std::vector<std::complex<double>> values(solver.eigenvalues().data(),
                                           solver.eigenvalues().data() + 6);
  // physics_refs.md section 6: eig(A)/N = +-sqrt(1 + 2 sqrt 7) = +-2.5082868,
  // +-sqrt(2 sqrt 7 - 1) i = +-2.0715942 i, +-2 i (saddle x centre x centre).
  const double real_pair = std::sqrt(1.0 + 2.0 * std::sqrt(7.0));
  const double imag_pair = std::sqrt(2.0 * std::sqrt(7.0) - 1.0);
  CHECK(real_pair == Approx(2.5082868).margin(1e-7));
  CHECK(imag_pair == Approx(2.0715942).margin(1e-7));
  const std::complex<double> expected[6] = {{real_pair, 0},  {-real_pair, 0}, {0, imag_pair},
                                            {0, -imag_pair}, {0, 2.0},        {0, -2.0}};
  for (const auto& want : expected) {
    double best = 1e300;
    for (const auto& got : values)
      best = std::min(best, std::abs(got - want));
    INFO("eigenvalue/N " << want << ": nearest distance " << best);
    report("[hill] eigenvalue/N (%.7f, %.7f): distance to nearest computed %.3e", want.real(),
           want.imag(), best);
    // Jacobian entries carry ~1e-10 relative finite-difference error (truncation (h/r)^2 and
    // rounding of the ~3e-10 m/s^2 terms over h); this well-separated spectrum inherits it
    // (measured <= 4.2e-10). Tolerance 1e-8.
    CHECK(best < 1e-8);
  }
}

}  // namespace
}  // namespace eglider
