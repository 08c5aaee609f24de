// The polyhedron's far field and its gradient tensor. With the solid's centroid at the origin the
// first correction to the point mass is the quadrupole, so |a - a_point| falls as r^-4 (relative
// error r^-2); moving the body off the origin adds a dipole term and the error falls as r^-3
// (relative r^-1). Both laws are tested as fitted log-log slopes. The gradient tensor is checked
// against central differences of the acceleration.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "kernels/physics/gravity.h"
#include "kernels/physics/polyhedron.h"
#include "tests/shape/shape_test_support.h"

namespace eglider {
namespace {

using test::kG;

// Least-squares slope of log(error) against log(r).
double log_log_slope(const std::vector<double>& r, const std::vector<double>& error) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const double n = static_cast<double>(r.size());
  for (size_t i = 0; i < r.size(); ++i) {
    const double x = std::log(r[i]), y = std::log(error[i]);
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

double far_field_slope(const ShapeMesh& mesh, double density, double r_first_m) {
  const PolyhedronData shape = build_polyhedron(mesh);
  const PolyhedronModel model = polyhedron_view(shape, density);
  const double mu = kG * density * shape.volume_m3;
  const Vec3 direction = (1.0 / std::sqrt(14.0)) * Vec3{1.0, 2.0, 3.0};
  std::vector<double> radii, errors;
  for (double r = r_first_m; r <= 16.0 * r_first_m; r *= 2.0) {
    const Vec3 p = r * direction;
    radii.push_back(r);
    errors.push_back(norm(polyhedron_acceleration(model, p) - point_mass_acceleration(mu, p)));
  }
  return log_log_slope(radii, errors);
}

TEST_CASE("Far field: the quadrupole error falls as r^-4, a dipole offset's as r^-3",
          "[polyhedron]") {
  // A body about 40 m long, r over four octaves from 200 m; offset by 4 m, from 800 m, where the
  // dipole term is ten times the quadrupole.
  ShapeMesh binary = contact_binary_mesh({{12.0, 10.0, 9.0}, {9.0, 8.0, 7.0}, 16.0}, 16, 24);
  const double centred = far_field_slope(binary, 2000.0, 200.0);
  for (Vec3& v : binary.vertices_m)
    v = v + Vec3{3.0, -2.0, 1.5};
  const double offset = far_field_slope(binary, 2000.0, 800.0);
  WARN("far-field |a - a_point| slopes: centroid at the origin " << centred << ", offset "
                                                                 << offset);
  CHECK(centred == Approx(-4.0).margin(0.05));
  CHECK(offset == Approx(-3.0).margin(0.1));
}

TEST_CASE("The gravity gradient equals central differences of the acceleration", "[polyhedron]") {
  const PolyhedronData shape =
      build_polyhedron(contact_binary_mesh({{12.0, 10.0, 9.0}, {9.0, 8.0, 7.0}, 16.0}, 16, 24));
  const PolyhedronModel model = polyhedron_view(shape, 2000.0);
  const Vec3 points[] = {{25.0, 3.0, -2.0}, {-4.0, 14.0, 6.0}, {2.0, -3.0, 1.0}, {60, 80, -90}};
  const double h = 1e-3;
  const Vec3 steps[3] = {{h, 0, 0}, {0, h, 0}, {0, 0, h}};
  double worst = 0.0;
  for (const Vec3& r : points) {
    const Mat3 g = polyhedron_gradient(model, r);
    double scale = 0.0;
    for (const auto& row : g.m)
      for (double v : row)
        scale = std::max(scale, std::fabs(v));
    for (int j = 0; j < 3; ++j) {
      const Vec3 d = (1.0 / (2.0 * h)) * (polyhedron_acceleration(model, r + steps[j]) -
                                          polyhedron_acceleration(model, r - steps[j]));
      const double column[3] = {d.x, d.y, d.z};
      for (int i = 0; i < 3; ++i) {
        INFO("point (" << r.x << ", " << r.y << ", " << r.z << "), entry " << i << j);
        const double error = std::fabs(g.m[i][j] - column[i]) / scale;
        worst = std::max(worst, error);
        CHECK(error < 1e-6);
        CHECK(g.m[i][j] == Approx(g.m[j][i]).epsilon(1e-12));
      }
    }
  }
  WARN("gradient vs central differences (h = 1 mm): worst error " << worst
                                                                  << " of the largest entry");
}

TEST_CASE("The potential's gradient is the acceleration", "[polyhedron]") {
  const PolyhedronData shape = build_polyhedron(ellipsoid_mesh({20.0, 12.0, 10.0}, 12, 16));
  const PolyhedronModel model = polyhedron_view(shape, 2000.0);
  const Vec3 r{23.0, -5.0, 4.0};
  const double h = 1e-3;
  const Vec3 steps[3] = {{h, 0, 0}, {0, h, 0}, {0, 0, h}};
  const Vec3 a = polyhedron_acceleration(model, r);
  const double expected[3] = {a.x, a.y, a.z};
  for (int j = 0; j < 3; ++j) {
    // eglider's potential is -U, and a = grad U.
    const double d = -(polyhedron_potential_m2_s2(model, r + steps[j]) -
                       polyhedron_potential_m2_s2(model, r - steps[j])) /
                     (2.0 * h);
    CHECK(d == Approx(expected[j]).epsilon(1e-6));
  }
}

}  // namespace
}  // namespace eglider
