// A polyhedral ellipsoid against the closed-form gravity of the homogeneous ellipsoid (MacMillan,
// The Theory of the Potential, 1930, ch. 3), written with Carlson's integrals (Boost.Math):
//   U = pi G rho a b c [2 R_F(A, B, C) - 2/3 (x^2 R_D(B, C, A) + y^2 R_D(A, C, B)
//                                              + z^2 R_D(A, B, C))],
//   g_x = -4/3 pi G rho a b c x R_D(B, C, A) (and cyclically),
// with A = a^2 + lambda, B = b^2 + lambda, C = c^2 + lambda, lambda the largest root of
// x^2/A + y^2/B + z^2/C = 1 outside (0 inside). The mesh's vertices lie on the surface, so the
// polyhedron is inscribed and its error is the missing volume, which falls as 1 / facets.
// Measured, worst over the points: 7.5e-2, 1.9e-2, 4.9e-3, 1.2e-3 for 224 to 16128 facets.
#include <catch2/catch.hpp>

#include <boost/math/special_functions/ellint_rd.hpp>
#include <boost/math/special_functions/ellint_rf.hpp>
#include <cmath>
#include <vector>

#include "kernels/physics/polyhedron.h"
#include "tests/shape/shape_test_support.h"

namespace eglider {
namespace {

using boost::math::ellint_rd;
using boost::math::ellint_rf;
using test::kG;

struct EllipsoidGravity {
  double potential;  // U > 0
  Vec3 acceleration;
};

EllipsoidGravity ellipsoid_gravity(Vec3 s, double density, Vec3 p) {
  const auto f = [&](double l) {
    return p.x * p.x / (s.x * s.x + l) + p.y * p.y / (s.y * s.y + l) + p.z * p.z / (s.z * s.z + l);
  };
  double lambda = 0.0;
  if (f(0.0) > 1.0) {
    double lo = 0.0, hi = dot(p, p);  // f(|p|^2) < 1
    for (int i = 0; i < 200; ++i) {
      const double mid = 0.5 * (lo + hi);
      (f(mid) > 1.0 ? lo : hi) = mid;
    }
    lambda = 0.5 * (lo + hi);
  }
  const double a2 = s.x * s.x + lambda, b2 = s.y * s.y + lambda, c2 = s.z * s.z + lambda;
  const double k = constants::kPi * kG * density * s.x * s.y * s.z;
  const double dx = ellint_rd(b2, c2, a2), dy = ellint_rd(a2, c2, b2), dz = ellint_rd(a2, b2, c2);
  return {k * (2.0 * ellint_rf(a2, b2, c2) -
               (2.0 / 3.0) * (p.x * p.x * dx + p.y * p.y * dy + p.z * p.z * dz)),
          {-(4.0 / 3.0) * k * p.x * dx, -(4.0 / 3.0) * k * p.y * dy, -(4.0 / 3.0) * k * p.z * dz}};
}

TEST_CASE("A polyhedral ellipsoid converges to the closed-form ellipsoid", "[polyhedron]") {
  const Vec3 axes{20.0, 12.0, 10.0};
  const double density = 2000.0;
  // On the three axes outside the body, one point off the axes, and one inside.
  const Vec3 points[] = {
      {30.0, 0.0, 0.0}, {0.0, 18.0, 0.0}, {0.0, 0.0, -15.0}, {17.0, 9.0, 8.0}, {5.0, 3.0, -2.0}};
  // Worst relative error of U and of g over the points, per mesh.
  std::vector<double> u_errors, g_errors;
  for (int rings : {8, 16, 32, 64}) {
    const PolyhedronData shape = build_polyhedron(ellipsoid_mesh(axes, rings, 2 * rings));
    const PolyhedronModel model = polyhedron_view(shape, density);
    double worst_u = 0.0, worst_g = 0.0;
    for (const Vec3& r : points) {
      const EllipsoidGravity ref = ellipsoid_gravity(axes, density, r);
      worst_u = std::max(worst_u, std::fabs(-polyhedron_potential_m2_s2(model, r) - ref.potential) /
                                      ref.potential);
      worst_g = std::max(worst_g, norm(polyhedron_acceleration(model, r) - ref.acceleration) /
                                      norm(ref.acceleration));
    }
    WARN(shape.facets.size() << " facets: worst relative error U " << worst_u << ", g " << worst_g);
    u_errors.push_back(worst_u);
    g_errors.push_back(worst_g);
  }
  // Four times the facets, a quarter of the error: the ratio is 4 within 0.5 from the coarsest
  // mesh and within 0.1 once asymptotic (the last two refinements), which also catches a bias
  // of 1e-5 relative in either quantity.
  for (const auto* errors : {&u_errors, &g_errors}) {
    const auto& e = *errors;
    CHECK(e[0] / e[1] == Approx(4.0).margin(0.5));
    CHECK(e[1] / e[2] == Approx(4.0).margin(0.1));
    CHECK(e[2] / e[3] == Approx(4.0).margin(0.1));
    CHECK(e[3] < 1.5e-3);
  }
}

}  // namespace
}  // namespace eglider
