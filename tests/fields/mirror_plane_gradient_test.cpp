// The gradient tensor on a mirror plane of a quarter grid: the mirrored trilinear interpolant has
// a kink there, and the plane's gradient is the mean of both one-sided slopes. A point a rounding
// error off the plane must get that same tensor, not the one-sided slope of its side.
#include <catch2/catch.hpp>

#include <cmath>

#include "fields/field_data.h"
#include "kernels/fields/grid_field.h"

namespace eglider {
namespace {

// phi = x (1 + y^2 + z^2) V (x, y, z in m) on a quarter grid (y >= 0, z >= 0 stored), even in y
// and z as a quarter grid requires: E = -(1 + y^2 + z^2, 2 x y, 2 x z). On the planes y = 0 and
// z = 0 its exact gradient tensor has dE_x/dy = dE_x/dz = 0; the first cell's one-sided slope of
// E_x is -h (h = 2 m), so a one-sided tensor entry differs from the plane's by h/2 = 1 V/m^2.
FieldData quarter_field() {
  FieldData field;
  GridGeometry& g = field.geometry;
  g.nodes[0] = 11;
  g.nodes[1] = 5;
  g.nodes[2] = 5;
  g.spacing_m = {2.0, 2.0, 2.0};
  g.grid_origin_m = {0.0, 0.0, 0.0};
  g.body_center_grid_m = {10.0, 0.0, 0.0};  // RIC x in [-10, 10], |y|, |z| <= 8
  g.symmetry = FieldSymmetry::kQuarterYZ;
  field.nodes.resize(4ull * 11 * 5 * 5);
  for (int k = 0; k < 5; ++k)
    for (int j = 0; j < 5; ++j)
      for (int i = 0; i < 11; ++i) {
        const double x = 2.0 * i - 10.0, y = 2.0 * j, z = 2.0 * k;
        double* n = &field.nodes[4ull * (i + 11 * (j + 5 * k))];
        n[0] = -(1.0 + y * y + z * z);
        n[1] = -2.0 * x * y;
        n[2] = -2.0 * x * z;
        n[3] = x * (1.0 + y * y + z * z);
      }
  return field;
}

double largest_difference(const Mat3& a, const Mat3& b) {
  double d = 0.0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      d = std::fmax(d, std::fabs(a.m[i][j] - b.m[i][j]));
  return d;
}

TEST_CASE("The mirror-plane gradient is continuous just off the plane", "[fields]") {
  const FieldData field = quarter_field();
  const GridField view = field.view();
  const double x = 3.3;
  const FieldGradientSample on = view.sample_with_gradient({x, 0.0, 0.0});
  // On both planes the entries that pair x with y or z are 0 (the exact tensor's), and
  // dE_y/dy = -2x (E_y is linear in y across the first cell, so trilinear is exact there).
  CHECK(on.grad_e_V_m2.m[0][1] == 0.0);
  CHECK(on.grad_e_V_m2.m[0][2] == 0.0);
  CHECK(on.grad_e_V_m2.m[1][1] == Approx(-2.0 * x).epsilon(1e-14));
  for (Vec3 off :
       {Vec3{x, 1e-12, 0.0}, Vec3{x, -1e-12, 0.0}, Vec3{x, 0.0, 1e-12}, Vec3{x, 1e-12, -1e-12}}) {
    INFO("at (" << off.x << ", " << off.y << ", " << off.z << ") m");
    const FieldGradientSample near = view.sample_with_gradient(off);
    // A 1e-12 m step moves an interpolant with slopes of order 10 V/m^2 by ~1e-11; a one-sided
    // slope would differ by 1 V/m^2.
    CHECK(largest_difference(near.grad_e_V_m2, on.grad_e_V_m2) < 1e-9);
    CHECK(norm(near.value.e_field_V_m - on.value.e_field_V_m) < 1e-9);
  }
  // Beyond the tolerance the interpolant's own one-sided slope applies: a quarter cell off the
  // plane, dE_x/dy is the first cell's slope -h = -2 V/m^2 (symmetrised with dE_y/dx = -2y).
  const FieldGradientSample quarter = view.sample_with_gradient({x, 0.5, 0.0});
  CHECK(quarter.grad_e_V_m2.m[0][1] == Approx(0.5 * (-2.0 - 2.0 * 0.5)).epsilon(1e-12));
}

}  // namespace
}  // namespace eglider
