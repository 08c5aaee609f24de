// The coefficients of a constant-density polyhedron (host/model/harmonics_from_shape) against
// references computed here by other means:
// - a box, exactly 12 triangles: the closed forms of its second moments, the zeros its symmetry
//   forces, and every coefficient to degree 8 from a product Gauss rule over the box itself
//   with Boost's associated Legendre functions (exact for the polynomial integrand, and another
//   evaluation of the harmonics: angles and P_nm(sin phi) rather than the Cartesian recursion);
// - the same box off the origin (the origin outside the body: tetrahedra of both signs);
// - polyhedral ellipsoids against the homogeneous ellipsoid's closed forms, converging with the
//   facets;
// - the field: eglider's SH evaluator with these coefficients against the polyhedron's own
//   gravity (Werner-Scheeres) outside the Brillouin sphere, converging with the degree.
// The fully normalised C_nm relate to the unnormalised ones by C_nm = N_nm Cbar_nm,
// N_nm = sqrt((2 - delta_m0)(2n + 1)(n - m)! / (n + m)!) (docs/gravity.md).
#include <catch2/catch.hpp>

#include <boost/math/special_functions/legendre.hpp>
#include <cmath>
#include <vector>

#include "host/base/errors.h"
#include "host/model/harmonics_from_shape.h"
#include "kernels/physics/polyhedron.h"
#include "kernels/physics/spherical_harmonics.h"
#include "tests/shape/shape_test_support.h"
#include "tests/support/temp_dir.h"

namespace eglider {
namespace {

using test::kG;

double normalisation(int n, int m) {
  return std::sqrt((m == 0 ? 1.0 : 2.0) * (2.0 * n + 1.0) * std::tgamma(n - m + 1.0) /
                   std::tgamma(n + m + 1.0));
}

ShapeMesh shifted(ShapeMesh mesh, Vec3 offset_m) {
  for (Vec3& v : mesh.vertices_m)
    v = v + offset_m;
  return mesh;
}

// Fully normalised coefficients of the box [c - h, c + h] from a 6-point Gauss-Legendre product
// rule in each axis (exact to degree 11 per axis), the harmonics evaluated in spherical
// coordinates: Cbar_nm = int (r/R)^n P_nm(sin phi) cos(m lambda) dV / (N_nm V) times
// (2 - delta_m0)(n - m)! / (n + m)!. Boost's P_nm carries the Condon-Shortley phase (-1)^m,
// which the geodesy convention does not.
struct Coefficients {
  std::vector<double> c, s;
};
Coefficients box_reference(Vec3 centre_m, Vec3 half_m, double radius_m, int degree) {
  const double nodes[6] = {-0.9324695142031521, -0.6612093864662645, -0.2386191860831969,
                           0.2386191860831969,  0.6612093864662645,  0.9324695142031521};
  const double weights[6] = {0.1713244923791704, 0.3607615730481386, 0.4679139345726910,
                             0.4679139345726910, 0.3607615730481386, 0.1713244923791704};
  const int pairs = harmonic_index(degree + 1, 0);
  Coefficients out{std::vector<double>(pairs, 0.0), std::vector<double>(pairs, 0.0)};
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      for (int k = 0; k < 6; ++k) {
        const Vec3 p{centre_m.x + half_m.x * nodes[i], centre_m.y + half_m.y * nodes[j],
                     centre_m.z + half_m.z * nodes[k]};
        const double w = weights[i] * weights[j] * weights[k] / 8.0;  // of the volume
        const double r = norm(p), u = p.z / r, lambda = std::atan2(p.y, p.x);
        for (int n = 0; n <= degree; ++n)
          for (int m = 0; m <= n; ++m) {
            const double legendre = (m % 2 ? -1.0 : 1.0) * boost::math::legendre_p(n, m, u);
            const double factor = (m == 0 ? 1.0 : 2.0) * std::tgamma(n - m + 1.0) /
                                  std::tgamma(n + m + 1.0) / normalisation(n, m);
            const double radial = w * std::pow(r / radius_m, n) * legendre * factor;
            out.c[harmonic_index(n, m)] += radial * std::cos(m * lambda);
            out.s[harmonic_index(n, m)] += radial * std::sin(m * lambda);
          }
      }
  return out;
}

TEST_CASE("A box's coefficients: closed forms, symmetry and a product-rule reference",
          "[harmonics]") {
  const double a = 1.5, b = 1.0, c = 0.6, radius = 2.0;
  const int degree = 8;
  const HarmonicCoefficientSet set =
      harmonics_from_shape(build_polyhedron(test::box_mesh({a, b, c})), degree, radius, 1.0);
  REQUIRE(set.degree == degree);
  REQUIRE(set.c.size() == static_cast<size_t>(harmonic_index(degree + 1, 0)));
  CHECK(set.c[0] == 1.0);
  // <x^2> = a^2 / 3: C20 = (<z^2> - (<x^2> + <y^2>) / 2) / R^2 and C22 = (2 / 4!) 3 <x^2 - y^2>
  // / R^2, unnormalised.
  const double c20 = (c * c - (a * a + b * b) / 2.0) / (3.0 * radius * radius);
  const double c22 = (a * a - b * b) / (12.0 * radius * radius);
  CHECK(set.c[harmonic_index(2, 0)] == Approx(c20 / normalisation(2, 0)).epsilon(1e-12));
  CHECK(set.c[harmonic_index(2, 2)] == Approx(c22 / normalisation(2, 2)).epsilon(1e-12));
  // Mirror symmetric in x, y and z: odd n, odd m and every S vanish (to rounding).
  for (int n = 0; n <= degree; ++n)
    for (int m = 0; m <= n; ++m) {
      INFO("n " << n << " m " << m);
      CHECK(std::fabs(set.s[harmonic_index(n, m)]) < 1e-15);
      if (n % 2 == 1 || m % 2 == 1)
        CHECK(std::fabs(set.c[harmonic_index(n, m)]) < 1e-15);
    }
  const Coefficients reference = box_reference({0.0, 0.0, 0.0}, {a, b, c}, radius, degree);
  for (int k = 0; k < harmonic_index(degree + 1, 0); ++k) {
    INFO("index " << k);
    CHECK(set.c[k] == Approx(reference.c[k]).epsilon(0.0).margin(1e-14));
  }
}

TEST_CASE("A box off the origin: the centroid in C10, C11, S11, the rest to the reference",
          "[harmonics]") {
  // The origin 1.3 m outside the box along x: some tetrahedra (origin, facet) are negative.
  const Vec3 half{0.5, 0.4, 0.3}, offset{1.8, -0.2, 0.5};
  const double radius = 3.0;
  const int degree = 6;
  const HarmonicCoefficientSet set = harmonics_from_shape(
      build_polyhedron(shifted(test::box_mesh(half), offset)), degree, radius, 1.0);
  // r P_10 = z, r P_11 cos(lambda) = x, r P_11 sin(lambda) = y; N_10 = N_11 = sqrt(3).
  const double scale = 1.0 / (std::sqrt(3.0) * radius);
  CHECK(set.c[harmonic_index(1, 0)] == Approx(offset.z * scale).epsilon(1e-12));
  CHECK(set.c[harmonic_index(1, 1)] == Approx(offset.x * scale).epsilon(1e-12));
  CHECK(set.s[harmonic_index(1, 1)] == Approx(offset.y * scale).epsilon(1e-12));
  const Coefficients reference = box_reference(offset, half, radius, degree);
  for (int k = 0; k < harmonic_index(degree + 1, 0); ++k) {
    INFO("index " << k);
    CHECK(set.c[k] == Approx(reference.c[k]).epsilon(0.0).margin(1e-14));
    CHECK(set.s[k] == Approx(reference.s[k]).epsilon(0.0).margin(1e-14));
  }
}

TEST_CASE("Polyhedral ellipsoids converge to the ellipsoid's C20 and C22", "[harmonics]") {
  // Homogeneous ellipsoid: <x^2> = a^2 / 5, so C20 = (2c^2 - a^2 - b^2) / (10 R^2) and
  // C22 = (a^2 - b^2) / (20 R^2), unnormalised. The meshes are inscribed (vertices on the
  // surface), so the moments miss O(h^2) of the volume: the error falls as 1 / facets.
  const Vec3 axes{20.0, 12.0, 10.0};
  const double radius = 20.0;
  const double c20 = (2.0 * axes.z * axes.z - axes.x * axes.x - axes.y * axes.y) /
                     (10.0 * radius * radius) / normalisation(2, 0);
  const double c22 =
      (axes.x * axes.x - axes.y * axes.y) / (20.0 * radius * radius) / normalisation(2, 2);
  std::vector<double> errors;
  for (int rings : {16, 32, 64}) {
    const PolyhedronData shape = build_polyhedron(ellipsoid_mesh(axes, rings, 2 * rings));
    const HarmonicCoefficientSet set = harmonics_from_shape(shape, 2, radius, 1.0);
    const double error = std::max(std::fabs(set.c[harmonic_index(2, 0)] / c20 - 1.0),
                                  std::fabs(set.c[harmonic_index(2, 2)] / c22 - 1.0));
    WARN(shape.facets.size() << " facets: worst relative error of C20, C22 " << error);
    errors.push_back(error);
  }
  CHECK(errors[0] / errors[1] == Approx(4.0).margin(0.3));
  CHECK(errors[1] / errors[2] == Approx(4.0).margin(0.1));
  CHECK(errors[2] < 1.5e-3);
}

TEST_CASE("The SH field of the computed coefficients converges to the polyhedron's",
          "[harmonics]") {
  // The contact binary, non-convex at its neck. Outside the Brillouin sphere the exterior
  // series converges geometrically, its terms falling as (R / r)^n |C_n| with |C_n| < 1: at
  // r = 2 R each four more degrees take off at least about 2^4 = 16 (tested: 8), and what the
  // series leaves out past degree N is below (1/2)^(N + 1).
  const double density = 2000.0;
  const PolyhedronData shape =
      build_polyhedron(contact_binary_mesh({{12.0, 10.0, 9.0}, {9.0, 8.0, 7.0}, 16.0}, 16, 32));
  const PolyhedronModel polyhedron = polyhedron_view(shape, density);
  const double brillouin = shape.bounding_radius_m;
  const double gm = kG * density * shape.volume_m3;
  const Vec3 directions[] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0},  {0, 0, -1},
                             {1, 1, 1}, {-2, 1, 3}, {3, -1, -2}};
  std::vector<double> errors;
  for (int degree : {4, 8, 12, 16, 20}) {
    const HarmonicCoefficientSet set = harmonics_from_shape(shape, degree, brillouin, gm);
    double worst = 0.0;
    for (Vec3 d : directions) {
      const Vec3 r = (2.0 * brillouin / norm(d)) * d;
      const HarmonicGravity sh = spherical_harmonic_gravity<false>(set.view(), r);
      const Vec3 a = polyhedron_acceleration(polyhedron, r);
      const double u = polyhedron_potential_m2_s2(polyhedron, r);
      worst = std::max({worst, norm(sh.acceleration_m_s2 - a) / norm(a),
                        std::fabs(sh.potential_m2_s2 - u) / std::fabs(u)});
    }
    WARN("degree " << degree << ": worst relative error of g and U at 2 R " << worst);
    errors.push_back(worst);
  }
  for (size_t i = 1; i < errors.size(); ++i)
    CHECK(errors[i] < errors[i - 1] / 8.0);
  CHECK(errors.back() < std::pow(0.5, 21));
}

TEST_CASE("Written coefficients read back as the same doubles", "[harmonics]") {
  const PolyhedronData shape =
      build_polyhedron(contact_binary_mesh({{12.0, 10.0, 9.0}, {9.0, 8.0, 7.0}, 16.0}, 8, 16));
  const HarmonicCoefficientSet set =
      harmonics_from_shape(shape, 10, shape.bounding_radius_m, 0.0017);
  testing::TempDir dir("eglider-shape-harmonics");
  write_eglider_harmonics(set, dir.file("h.txt"), {"a comment", "and another"});
  const HarmonicCoefficientSet back = load_harmonic_coefficients(dir.file("h.txt"));
  CHECK(back.format == "eglider");
  CHECK(back.degree == set.degree);
  CHECK(back.reference_radius_m == set.reference_radius_m);
  CHECK(back.gm_m3_s2 == set.gm_m3_s2);
  CHECK(back.c == set.c);
  CHECK(back.s == set.s);
}

TEST_CASE("Coefficients that overflow name the reference radius", "[harmonics]") {
  const PolyhedronData box = build_polyhedron(test::box_mesh({1.0, 1.0, 1.0}));
  // (1.7 m / 1 um)^60 is about 1e374, past the largest double.
  CHECK_THROWS_WITH(harmonics_from_shape(box, 60, 1e-6, 1.0),
                    Catch::Matchers::Contains("reference radius 1e-06 m"));
}

}  // namespace
}  // namespace eglider
