// Trilinear sampling on the CPU: exact on linear fields, gradients consistent with the
// interpolant, mirroring on all four quadrants, outside-domain behaviour.
#include <catch2/catch.hpp>

#include <cmath>

#include "fields/field_data.h"

namespace eglider {
namespace {

// phi = c0 + g . r_grid is reproduced exactly by trilinear interpolation (and so is E = -g).
FieldData linear_field(const GridGeometry& geometry, Vec3 gradient_V_m, double offset_V) {
  FieldData field;
  field.geometry = geometry;
  const int nx = geometry.nodes[0], ny = geometry.nodes[1], nz = geometry.nodes[2];
  field.nodes.resize(4ull * nx * ny * nz);
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const Vec3 grid =
            geometry.grid_origin_m +
            Vec3{i * geometry.spacing_m.x, j * geometry.spacing_m.y, k * geometry.spacing_m.z};
        const Vec3 r = grid - geometry.body_center_grid_m;
        double* n = &field.nodes[4ull * (i + nx * (j + static_cast<size_t>(ny) * k))];
        n[0] = -gradient_V_m.x;
        n[1] = -gradient_V_m.y;
        n[2] = -gradient_V_m.z;
        n[3] = offset_V + dot(gradient_V_m, r);
      }
  return field;
}

GridGeometry small_grid(FieldSymmetry symmetry) {
  GridGeometry g{};
  g.nodes[0] = 9;
  g.nodes[1] = 6;
  g.nodes[2] = 5;
  g.spacing_m = {1.4, 1.4, 1.4};
  g.grid_origin_m = {0.0, 0.0, 0.0};
  g.body_center_grid_m = {5.6, 0.0, 0.0};
  g.symmetry = symmetry;
  return g;
}

TEST_CASE("Trilinear interpolation reproduces a linear potential exactly", "[fields]") {
  GridGeometry g = small_grid(FieldSymmetry::kNone);
  g.body_center_grid_m = {5.6, 3.5, 2.8};
  const Vec3 gradient{0.3, -0.7, 0.25};
  const FieldData field = linear_field(g, gradient, 2.0);
  const GridField view = field.view();
  for (Vec3 r : {Vec3{0.1, 0.2, -0.3}, Vec3{-5.5, -3.4, -2.7}, Vec3{5.6, 3.5, 2.8},
                 Vec3{1.234, -2.2, 1.7}}) {
    const FieldGradientSample s = view.sample_with_gradient(r);
    REQUIRE(s.value.inside_domain);
    // Rounding only: a few ulps of values of order 10 V.
    CHECK(s.value.potential_V == Approx(2.0 + dot(gradient, r)).margin(1e-12));
    CHECK(s.value.e_field_V_m.x == Approx(-gradient.x).margin(1e-14));
    CHECK(s.value.e_field_V_m.y == Approx(-gradient.y).margin(1e-14));
    for (const auto& row : s.grad_e_V_m2.m)
      for (double v : row)
        CHECK(std::fabs(v) < 1e-13);
  }
}

TEST_CASE("The gradient tensor is the derivative of the interpolant", "[fields]") {
  // A field with cross terms, E_x = x y z style, sampled inside one cell: central differences of
  // the interpolated E (step 1e-5 m, error ~1e-10) must match the analytic gradient.
  GridGeometry g = small_grid(FieldSymmetry::kNone);
  FieldData field;
  field.geometry = g;
  field.nodes.resize(4ull * 9 * 6 * 5);
  for (size_t n = 0; n < field.nodes.size(); ++n)
    field.nodes[n] = std::sin(0.37 * n);
  const GridField view = field.view();
  const Vec3 r{-1.0, 2.1, 3.3};
  const FieldGradientSample s = view.sample_with_gradient(r);
  const double h = 1e-5;
  const Vec3 axes[3] = {{h, 0, 0}, {0, h, 0}, {0, 0, h}};
  double numeric[3][3];
  for (int j = 0; j < 3; ++j) {
    const Vec3 plus = view.sample(r + axes[j]).e_field_V_m;
    const Vec3 minus = view.sample(r - axes[j]).e_field_V_m;
    numeric[0][j] = (plus.x - minus.x) / (2 * h);
    numeric[1][j] = (plus.y - minus.y) / (2 * h);
    numeric[2][j] = (plus.z - minus.z) / (2 * h);
  }
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      CHECK(s.grad_e_V_m2.m[i][j] == Approx(0.5 * (numeric[i][j] + numeric[j][i])).margin(1e-8));
}

TEST_CASE("Quarter-domain mirroring flips E_y and E_z and keeps phi even", "[fields]") {
  const GridGeometry g = small_grid(FieldSymmetry::kQuarterYZ);
  FieldData field;
  field.geometry = g;
  field.nodes.resize(4ull * 9 * 6 * 5);
  for (size_t n = 0; n < field.nodes.size(); ++n)
    field.nodes[n] = std::cos(0.11 * n) + 0.1 * n;
  const GridField view = field.view();
  const Vec3 r{1.3, 2.2, 3.1};
  const FieldGradientSample base = view.sample_with_gradient(r);
  for (double sy : {1.0, -1.0})
    for (double sz : {1.0, -1.0}) {
      const FieldGradientSample s = view.sample_with_gradient({r.x, sy * r.y, sz * r.z});
      REQUIRE(s.value.inside_domain);
      CHECK(s.value.potential_V == base.value.potential_V);
      CHECK(s.value.e_field_V_m.x == base.value.e_field_V_m.x);
      CHECK(s.value.e_field_V_m.y == sy * base.value.e_field_V_m.y);
      CHECK(s.value.e_field_V_m.z == sz * base.value.e_field_V_m.z);
      const double sign[3] = {1.0, sy, sz};
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
          CHECK(s.grad_e_V_m2.m[i][j] == sign[i] * sign[j] * base.grad_e_V_m2.m[i][j]);
    }
}

TEST_CASE("On a mirror plane the gradient is the mean of both sides", "[fields]") {
  const GridGeometry g = small_grid(FieldSymmetry::kQuarterYZ);
  FieldData field;
  field.geometry = g;
  field.nodes.resize(4ull * 9 * 6 * 5);
  for (size_t n = 0; n < field.nodes.size(); ++n)
    field.nodes[n] = std::cos(0.11 * n) + 0.1 * n;
  const GridField view = field.view();
  const Vec3 on_plane{1.3, 0.0, 2.1};
  const double h = 1e-6;
  const FieldGradientSample s = view.sample_with_gradient(on_plane);
  const double left =
      (view.sample(on_plane).e_field_V_m.x - view.sample({1.3, -h, 2.1}).e_field_V_m.x) / h;
  const double right =
      (view.sample({1.3, h, 2.1}).e_field_V_m.x - view.sample(on_plane).e_field_V_m.x) / h;
  CHECK(left == Approx(-right).epsilon(1e-6));  // the kink: E_x is even in y
  // dE_x/dy averages to 0 on the plane, so the symmetrised entry is half of dE_y/dx.
  const double dey_dx = (view.sample({1.3 + h, 0.0, 2.1}).e_field_V_m.y -
                         view.sample({1.3 - h, 0.0, 2.1}).e_field_V_m.y) /
                        (2 * h);
  CHECK(s.grad_e_V_m2.m[0][1] == Approx(0.5 * dey_dx).margin(1e-6));
}

TEST_CASE("Points outside the stored domain sample as zero and report it", "[fields]") {
  const GridGeometry g = small_grid(FieldSymmetry::kQuarterYZ);
  const FieldData field = linear_field(g, {0.1, 0.2, 0.3}, 1.0);
  const GridField view = field.view();
  // x range of the grid in RIC: [-5.6, 5.6]; y, z: |y| <= 7, |z| <= 5.6 after mirroring.
  for (Vec3 r : {Vec3{-5.7, 0, 0}, Vec3{5.61, 1, 1}, Vec3{0, 7.01, 0}, Vec3{0, -7.01, 0},
                 Vec3{0, 0, -5.7}}) {
    const FieldSample s = view.sample(r);
    CHECK_FALSE(s.inside_domain);
    CHECK(s.potential_V == 0.0);
    CHECK(view.domain_distance_m(r) < 0.0);
  }
  CHECK(view.domain_distance_m({0.0, 0.0, 0.0}) == Approx(5.6));
  CHECK(view.domain_distance_m({0.0, -6.0, 0.0}) == Approx(1.0));
}

TEST_CASE("Claimed grid sizes are checked before allocation", "[fields]") {
  CHECK_THROWS_WITH(check_claimed_node_count(10000, 10000, 10000, "big.h5"),
                    Catch::Contains("big.h5") && Catch::Contains("refusing to allocate"));
  CHECK_THROWS_WITH(check_claimed_node_count(1, 5, 5, "thin.h5"),
                    Catch::Contains("at least 2 nodes"));
  CHECK_NOTHROW(check_claimed_node_count(121, 31, 31, "study.h5"));
}

}  // namespace
}  // namespace eglider
