// Gradient of a quadratic potential, and the left_field event of a gridded field whose outside
// policy is "error".
#include <catch2/catch.hpp>

#include <cmath>

#include "fields/field_data.h"
#include "kernels/physics/dynamics.h"
#include "kernels/propagate.h"

namespace eglider {
namespace {

GridGeometry box_grid() {
  GridGeometry g{};
  g.nodes[0] = 11;
  g.nodes[1] = 9;
  g.nodes[2] = 7;
  g.spacing_m = {2.0, 2.0, 2.0};
  g.grid_origin_m = {0.0, 0.0, 0.0};
  g.body_center_grid_m = {10.0, 8.0, 6.0};  // RIC x in [-10, 10], y in [-8, 8], z in [-6, 6]
  g.symmetry = FieldSymmetry::kNone;
  return g;
}

TEST_CASE("The gradient tensor of a quadratic potential is minus its Hessian", "[fields]") {
  // phi = 1/2 r.A r + b.r with A symmetric: E = -(A r + b) is linear, so trilinear
  // interpolation is exact and G_e = -A at every point (rounding only).
  const double a[3][3] = {{0.02, -0.005, 0.01}, {-0.005, -0.03, 0.004}, {0.01, 0.004, 0.01}};
  const double b[3] = {0.3, -0.1, 0.2};
  FieldData field;
  field.geometry = box_grid();
  field.nodes.resize(4ull * 11 * 9 * 7);
  for (int k = 0; k < 7; ++k)
    for (int j = 0; j < 9; ++j)
      for (int i = 0; i < 11; ++i) {
        const double r[3] = {2.0 * i - 10.0, 2.0 * j - 8.0, 2.0 * k - 6.0};
        double* n = &field.nodes[4ull * (i + 11 * (j + 9 * k))];
        double phi = 0.0;
        for (int p = 0; p < 3; ++p) {
          double ar = 0.0;
          for (int q = 0; q < 3; ++q)
            ar += a[p][q] * r[q];
          n[p] = -(ar + b[p]);
          phi += 0.5 * r[p] * ar + b[p] * r[p];
        }
        n[3] = phi;
      }
  const GridField view = field.view();
  for (Vec3 r : {Vec3{0.3, -0.7, 1.1}, Vec3{-9.5, 7.9, -5.2}, Vec3{4.0, 2.0, 0.0}}) {
    const FieldGradientSample s = view.sample_with_gradient(r);
    for (int p = 0; p < 3; ++p)
      for (int q = 0; q < 3; ++q)
        CHECK(s.grad_e_V_m2.m[p][q] == Approx(-a[p][q]).margin(1e-15));
    const double rr[3] = {r.x, r.y, r.z};
    double ar0 = 0.0;
    for (int q = 0; q < 3; ++q)
      ar0 += a[0][q] * rr[q];
    CHECK(s.value.e_field_V_m.x == Approx(-(ar0 + b[0])).margin(1e-14));
  }
}

TEST_CASE("Leaving a gridded field with outside = error ends the run at the boundary", "[fields]") {
  // All forces off, uniform motion along +x from the centre at 1e-3 m/s: the domain edge at
  // x = 10 m is reached at t = 10 / 1e-3 = 10000 s.
  FieldData field;
  field.geometry = box_grid();
  field.nodes.assign(4ull * 11 * 9 * 7, 0.0);
  DynamicsModel model{};
  model.frame.kind = FrameModelKind::kClohessyWiltshire;
  model.frame.orbit = {1.495978707e11, 0.0, 0.0, 0.0, 0.0};
  const TranslationalRhs<GridField> rhs{model, field.view()};
  for (IntegratorKind integrator : {IntegratorKind::kRk4, IntegratorKind::kDopri5}) {
    PropagationSettings settings{
        integrator, 7.0, 20000.0, 1e-10, 1e-12, 1e-6, 500.0, 100000000LL, {0.0, 1e9, 1e-6, true}};
    NullObserver observer;
    const auto result = propagate(
        rhs, settings, make_translational_state({0.0, 0.5, 0.5}, {1e-3, 0.0, 0.0}), observer);
    REQUIRE(result.outcome == Outcome::kLeftField);
    REQUIRE(result.has_event);
    CHECK(result.event.kind == EventKind::kLeftField);
    CHECK(result.event.t_s == Approx(10000.0).margin(1e-5));
    CHECK(result.event.position_m.x == Approx(10.0).margin(1e-8));
    // With outside = zero the same run completes.
    settings.events.field_boundary_terminal = false;
    CHECK(propagate(rhs, settings, make_translational_state({0.0, 0.5, 0.5}, {1e-3, 0.0, 0.0}),
                    observer)
              .outcome == Outcome::kCompleted);
  }
}

}  // namespace
}  // namespace eglider
