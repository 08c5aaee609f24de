// Point-mass gravity (study eqs. 13-14): acceleration against mu/r^2 along -r_hat, the gradient
// tensor against central differences of the acceleration, Laplace (trace 0), symmetry, and its
// eigen-decomposition mu/r^3 (2, -1, -1) with the 2 along r_hat.
#include <catch2/catch.hpp>

#include <Eigen/Dense>
#include <cmath>

#include "kernels/physics/gravity.h"
#include "tests/physics/physics_test_support.h"

namespace eglider {
namespace {

using test::report;

constexpr double kMu = 0.0017;  // physics-notes.md reference case, m^3/s^2
const FrameModel kNoFrame{};    // the point mass ignores the frame and the time

const Vec3 kPoints[] = {{30.0, 0.0, 0.0},   {0.0, -14.5, 0.0},   {0.0, 0.0, 100.0},
                        {20.0, 10.0, 15.0}, {-18.0, 25.0, -7.0}, {1200.0, -3400.0, 777.0},
                        {1e-3, 2e-3, -3e-3}};

Eigen::Matrix3d to_eigen(const Mat3& m) {
  Eigen::Matrix3d out;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      out(i, j) = m.m[i][j];
  return out;
}

Eigen::Vector3d to_eigen(Vec3 v) {
  return {v.x, v.y, v.z};
}

TEST_CASE("Point-mass acceleration is mu/r^2 toward the centre", "[gravity]") {
  const GravityModel gravity{GravityModelKind::kPointMass, kMu, {}};
  for (const Vec3& r : kPoints) {
    const Vec3 a = gravity_acceleration(gravity, kNoFrame, 0.0, r);
    const double rn = norm(r);
    INFO("r (" << r.x << ", " << r.y << ", " << r.z << ")");
    // Newton's law; a handful of roundings: 1e-14 relative.
    CHECK(norm(a) == Approx(kMu / (rn * rn)).epsilon(1e-14));
    // Direction -r_hat: the cosine with -r is 1 to rounding.
    CHECK(dot(a, r) / (norm(a) * rn) == Approx(-1.0).epsilon(1e-14));
    // Potential -mu/r.
    CHECK(gravity_potential(gravity, kNoFrame, 0.0, r) == Approx(-kMu / rn).epsilon(1e-15));
  }
}

TEST_CASE("Point-mass gradient tensor matches finite differences", "[gravity]") {
  const GravityModel gravity{GravityModelKind::kPointMass, kMu, {}};
  double worst = 0.0;
  for (const Vec3& r : kPoints) {
    const Mat3 g = gravity_gradient(gravity, kNoFrame, 0.0, r);
    const double rn = norm(r);
    const double scale = kMu / (rn * rn * rn);  // the tensor's eigenvalues are (2, -1, -1) scale
    // Central differences with h = 1e-5 r: truncation ~4 (h/r)^2 = 4e-10 of the scale (the
    // coefficient 4 measured at h = 1e-4 r), rounding ~ulps(mu/r^2) / h ~ 3e-11 of the scale.
    // Tolerance 1e-8 scale.
    const double h = 1e-5 * rn;
    const Vec3 steps[3] = {{h, 0, 0}, {0, h, 0}, {0, 0, h}};
    for (int j = 0; j < 3; ++j) {
      const Vec3 diff =
          (1.0 / (2.0 * h)) * (gravity_acceleration(gravity, kNoFrame, 0.0, r + steps[j]) -
                               gravity_acceleration(gravity, kNoFrame, 0.0, r - steps[j]));
      const double column[3] = {diff.x, diff.y, diff.z};
      for (int i = 0; i < 3; ++i) {
        const double err = std::fabs(g.m[i][j] - column[i]) / scale;
        worst = std::fmax(worst, err);
        INFO("r (" << r.x << ", " << r.y << ", " << r.z << ") entry " << i << j);
        CHECK(err < 1e-8);
      }
    }
    // Laplace's equation outside the mass: trace 0 to rounding (three terms of size ~scale).
    CHECK(std::fabs(trace(g)) < 1e-14 * scale);
    // Symmetric (a = -grad of a potential).
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < i; ++j)
        CHECK(std::fabs(g.m[i][j] - g.m[j][i]) <= 1e-15 * scale);
  }
  report("[gravity] gradient vs central differences: worst error %.3e (units of mu/r^3)", worst);
}

TEST_CASE("Point-mass gradient eigenvalues are mu/r^3 (2, -1, -1)", "[gravity]") {
  const GravityModel gravity{GravityModelKind::kPointMass, kMu, {}};
  for (const Vec3& r : kPoints) {
    const double rn = norm(r);
    const double scale = kMu / (rn * rn * rn);
    const Eigen::Matrix3d g = to_eigen(gravity_gradient(gravity, kNoFrame, 0.0, r));
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(g);
    REQUIRE(eig.info() == Eigen::Success);
    const Eigen::Vector3d values = eig.eigenvalues() / scale;  // ascending
    INFO("r (" << r.x << ", " << r.y << ", " << r.z << ") eigenvalues/scale "
               << values.transpose());
    // Closed form G = mu/r^3 (3 r_hat r_hat^T - I); the solver is backward stable: 1e-13.
    CHECK(values(0) == Approx(-1.0).margin(1e-13));
    CHECK(values(1) == Approx(-1.0).margin(1e-13));
    CHECK(values(2) == Approx(2.0).margin(1e-13));
    // The stretching eigenvector (eigenvalue 2) is radial; the degenerate pair spans the
    // tangent plane, so only the radial one is unique.
    const Eigen::Vector3d radial = to_eigen(r).normalized();
    CHECK(std::fabs(eig.eigenvectors().col(2).dot(radial)) == Approx(1.0).margin(1e-12));
  }
}

}  // namespace
}  // namespace eglider
