// The tricubic interpolant of phi (kernels/fields/tricubic.h): E = -grad phi and grad E = -grad
// grad phi of the one interpolant (against finite differences), C1 across cell faces,
// exactness on quadratics, the mirror planes, and its convergence order on the analytic
// debye-sphere field.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>

#include "fields/field_data.h"
#include "fields/field_loader.h"
#include "fields/synthetic/debye_sphere_model.h"
#include "fields/synthetic/synthetic_grid.h"
#include "kernels/fields/tricubic_grid_field.h"

namespace eglider {
namespace {

using Potential = std::function<double(Vec3)>;

// A grid whose RIC box is [lo, lo + h (n - 1)] per axis (body centre at the RIC origin), with
// phi(r) at every node; the stored E is left zero, which the tricubic sampler never reads.
FieldData potential_grid(const int (&n)[3], Vec3 lo_m, double h_m, FieldSymmetry symmetry,
                         const Potential& phi) {
  FieldData field;
  GridGeometry& g = field.geometry;
  g.nodes[0] = n[0];
  g.nodes[1] = n[1];
  g.nodes[2] = n[2];
  g.spacing_m = {h_m, h_m, h_m};
  g.grid_origin_m = {0.0, 0.0, 0.0};
  g.body_center_grid_m = -1.0 * lo_m;
  g.symmetry = symmetry;
  field.nodes.assign(4ull * n[0] * n[1] * n[2], 0.0);
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i)
        field.nodes[4ull * (i + n[0] * (j + static_cast<long long>(n[1]) * k)) + 3] =
            phi(lo_m + Vec3{h_m * i, h_m * j, h_m * k});
  return field;
}

// A smooth potential with every kind of term (and no symmetry), volts with r in metres.
double wavy_potential(Vec3 r) {
  return 5.0 * std::sin(0.31 * r.x + 0.2) * std::cos(0.23 * r.y - 0.4) * std::exp(0.05 * r.z) +
         0.02 * r.x * r.y - 0.3 * r.z;
}

Vec3 axis(int a) {
  return {a == 0 ? 1.0 : 0.0, a == 1 ? 1.0 : 0.0, a == 2 ? 1.0 : 0.0};
}
double component(Vec3 v, int a) {
  return a == 0 ? v.x : (a == 1 ? v.y : v.z);
}

TEST_CASE("tricubic-phi: E is minus the gradient of the interpolated phi, grad E its derivative",
          "[fields][tricubic]") {
  // Central differences of the returned phi and E at random points. phi is a piecewise cubic that
  // is C1: the difference of phi over +-d has error d^2 |phi'''| / 6 (~1e-12 V/m for d = 1e-5 m)
  // plus rounding 1e-16 |phi| / d (~1e-10 V/m); the difference of E crosses a face only where
  // the Hessian jumps, so points lie at least 1e-3 cells from any face.
  const int n[3] = {14, 11, 9};
  for (FieldSymmetry symmetry : {FieldSymmetry::kNone, FieldSymmetry::kQuarterYZ}) {
    const bool quarter = symmetry == FieldSymmetry::kQuarterYZ;
    const Vec3 lo = quarter ? Vec3{-6.5, 0.0, 0.0} : Vec3{-6.5, -5.0, -4.0};
    const FieldData field = potential_grid(n, lo, 1.0, symmetry, wavy_potential);
    const TricubicGridField f = tricubic_view(field.view());
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> ux(-6.0, 6.0), uy(-4.5, 4.5), uz(-3.5, 3.5);
    const double d = 1e-5;
    double worst_gradient = 0.0, worst_hessian = 0.0;
    int tested = 0;
    while (tested < 400) {
      const Vec3 r{ux(rng), uy(rng), uz(rng)};
      const Vec3 c = r - lo;
      bool near_face = false;
      for (double u : {c.x, std::fabs(r.y) - (quarter ? 0.0 : lo.y), std::fabs(r.z) - lo.z}) {
        const double frac = u - std::floor(u);
        near_face = near_face || std::min(frac, 1.0 - frac) < 1e-3;
      }
      if (near_face || (quarter && (std::fabs(r.y) < 1e-3 || std::fabs(r.z) < 1e-3)))
        continue;
      ++tested;
      const FieldGradientSample s = f.sample_with_gradient(r);
      REQUIRE(s.value.inside_domain);
      for (int a = 0; a < 3; ++a) {
        const FieldGradientSample plus = f.sample_with_gradient(r + d * axis(a));
        const FieldGradientSample minus = f.sample_with_gradient(r - d * axis(a));
        const double fd_e = -(plus.value.potential_V - minus.value.potential_V) / (2.0 * d);
        worst_gradient =
            std::max(worst_gradient, std::fabs(fd_e - component(s.value.e_field_V_m, a)));
        for (int b = 0; b < 3; ++b) {
          const double fd =
              (component(plus.value.e_field_V_m, b) - component(minus.value.e_field_V_m, b)) /
              (2.0 * d);
          worst_hessian = std::max(worst_hessian, std::fabs(fd - s.grad_e_V_m2.m[b][a]));
        }
      }
      // sample() is the value path of the same interpolant.
      const FieldSample value = f.sample(r);
      CHECK(value.potential_V == s.value.potential_V);
      CHECK(norm(value.e_field_V_m - s.value.e_field_V_m) <= 1e-13);
    }
    WARN("symmetry " << static_cast<int>(symmetry) << ": |E + grad phi| " << worst_gradient
                     << " V/m, |grad E - FD| " << worst_hessian << " V/m^2");
    CHECK(worst_gradient < 1e-9);  // E is of order 1 V/m
    CHECK(worst_hessian < 1e-8);   // grad E of order 1 V/m^2; FD error d^2 |E'''| + 1e-16 / d
  }
}

TEST_CASE("tricubic-phi: phi and E are continuous across cell faces, the Hessian is not",
          "[fields][tricubic]") {
  const int n[3] = {10, 10, 10};
  const FieldData field =
      potential_grid(n, {-4.5, -4.5, -4.5}, 1.0, FieldSymmetry::kNone, wavy_potential);
  const TricubicGridField f = tricubic_view(field.view());
  const double d = 1e-9;  // m either side of the face
  double worst_phi = 0.0, worst_e = 0.0, largest_hessian_jump = 0.0;
  for (int a = 0; a < 3; ++a)
    for (double face : {-2.5, 0.5, 3.5})
      for (Vec3 p : {Vec3{0.3, -1.7, 2.2}, Vec3{-3.1, 1.25, -0.6}, Vec3{2.9, 2.9, -4.1}}) {
        Vec3 at = p;
        (a == 0 ? at.x : (a == 1 ? at.y : at.z)) = face;
        const FieldGradientSample below = f.sample_with_gradient(at - d * axis(a));
        const FieldGradientSample above = f.sample_with_gradient(at + d * axis(a));
        worst_phi =
            std::max(worst_phi, std::fabs(above.value.potential_V - below.value.potential_V));
        worst_e = std::max(worst_e, norm(above.value.e_field_V_m - below.value.e_field_V_m));
        largest_hessian_jump = std::max(
            largest_hessian_jump, std::fabs(above.grad_e_V_m2.m[a][a] - below.grad_e_V_m2.m[a][a]));
      }
  WARN("jumps over 2e-9 m: phi " << worst_phi << " V, E " << worst_e << " V/m, d2phi/dx2 "
                                 << largest_hessian_jump << " V/m^2");
  // phi and E change by at most 2d times their slopes (~5 V/m and ~2 V/m^2) plus rounding.
  CHECK(worst_phi < 2e-8);
  CHECK(worst_e < 1e-8);
  // C1, not C2: the second derivative does jump (which the test of C1 would not see).
  CHECK(largest_hessian_jump > 1e-3);
}

// phi = c + b.r + 1/2 r.A r: the Catmull-Rom slopes of a quadratic are exact, and so is the
// quadratic extrapolation beyond the outer faces, so the interpolant is the quadratic itself.
struct Quadratic {
  double c, b[3], a[3][3];
  double phi(Vec3 r) const {
    const double x[3] = {r.x, r.y, r.z};
    double v = c;
    for (int p = 0; p < 3; ++p) {
      v += b[p] * x[p];
      for (int q = 0; q < 3; ++q)
        v += 0.5 * a[p][q] * x[p] * x[q];
    }
    return v;
  }
  double e(Vec3 r, int p) const {
    const double x[3] = {r.x, r.y, r.z};
    double g = b[p];
    for (int q = 0; q < 3; ++q)
      g += a[p][q] * x[q];
    return -g;
  }
};

void check_reproduces(const Quadratic& q, const TricubicGridField& f,
                      const std::vector<Vec3>& points) {
  for (Vec3 r : points) {
    const FieldGradientSample s = f.sample_with_gradient(r);
    REQUIRE(s.value.inside_domain);
    CHECK(s.value.potential_V == Approx(q.phi(r)).margin(1e-12));
    for (int p = 0; p < 3; ++p) {
      CHECK(component(s.value.e_field_V_m, p) == Approx(q.e(r, p)).margin(1e-12));
      for (int k = 0; k < 3; ++k)
        CHECK(s.grad_e_V_m2.m[p][k] == Approx(-q.a[p][k]).margin(1e-11));
    }
  }
}

TEST_CASE("tricubic-phi reproduces quadratics exactly, up to the outer faces",
          "[fields][tricubic]") {
  const Quadratic q{
      1.5, {0.3, -0.2, 0.7}, {{0.04, -0.01, 0.02}, {-0.01, -0.06, 0.008}, {0.02, 0.008, 0.02}}};
  const int n[3] = {9, 7, 6};
  const FieldData field = potential_grid(n, {-4.0, -3.0, -2.5}, 1.0, FieldSymmetry::kNone,
                                         [&](Vec3 r) { return q.phi(r); });
  // Interior cells, the first and last cell of every axis, and points on the outer faces.
  check_reproduces(q, tricubic_view(field.view()),
                   {{0.3, -0.7, 1.1},
                    {-3.9, 2.95, -2.4},
                    {3.99, -2.9, 2.5},
                    {4.0, 3.0, -2.5},
                    {-4.0, -3.0, 2.5},
                    {-3.5, 0.0, 0.25}});
  SECTION("an axis of only 2 nodes extrapolates linearly: exact for phi linear along it") {
    const Quadratic flat_z{
        1.0, {0.2, 0.1, -0.4}, {{0.03, 0.01, 0.0}, {0.01, -0.02, 0.0}, {0, 0, 0}}};
    const int thin[3] = {6, 5, 2};
    const FieldData slab = potential_grid(thin, {-2.5, -2.0, -0.5}, 1.0, FieldSymmetry::kNone,
                                          [&](Vec3 r) { return flat_z.phi(r); });
    check_reproduces(flat_z, tricubic_view(slab.view()),
                     {{0.3, -0.7, 0.1}, {-2.4, 1.95, -0.5}, {2.5, 2.0, 0.5}});
  }
}

TEST_CASE("tricubic-phi on a mirrored grid equals the interpolant of the whole symmetric grid",
          "[fields][tricubic]") {
  // phi even in y and z. The quarter grid stores y, z >= 0; across each mirror plane its stencil
  // reads the mirrored nodes, so it must agree with the same interpolation on the unfolded grid
  // (which has real nodes there) to rounding, on both sides of the planes, with E_y, E_z odd.
  const Potential even = [](Vec3 r) {
    return 4.0 * std::cos(0.4 * r.y) * std::exp(-0.1 * r.z * r.z) * std::sin(0.3 * r.x + 1.0);
  };
  const int half[3] = {8, 6, 5}, whole[3] = {8, 11, 9};
  const FieldData quarter =
      potential_grid(half, {-3.5, 0.0, 0.0}, 1.0, FieldSymmetry::kQuarterYZ, even);
  const FieldData full = potential_grid(whole, {-3.5, -5.0, -4.0}, 1.0, FieldSymmetry::kNone, even);
  const TricubicGridField fq = tricubic_view(quarter.view()), ff = tricubic_view(full.view());
  double worst = 0.0;
  for (Vec3 r : {Vec3{0.2, 0.3, 0.4}, Vec3{-1.3, -0.45, 0.9}, Vec3{2.1, 0.7, -0.05},
                 Vec3{0.0, -3.3, -2.7}, Vec3{1.7, 1e-9, -1e-9}, Vec3{-3.0, -0.999, 0.5}}) {
    const FieldGradientSample a = fq.sample_with_gradient(r), b = ff.sample_with_gradient(r);
    worst = std::max({worst, std::fabs(a.value.potential_V - b.value.potential_V),
                      norm(a.value.e_field_V_m - b.value.e_field_V_m)});
    for (int p = 0; p < 3; ++p)
      for (int k = 0; k < 3; ++k)
        worst = std::max(worst, std::fabs(a.grad_e_V_m2.m[p][k] - b.grad_e_V_m2.m[p][k]));
  }
  CHECK(worst < 1e-13);
  SECTION("on a mirror plane the normal component vanishes exactly") {
    const FieldSample s = fq.sample({0.7, 0.0, 1.3});
    CHECK(s.e_field_V_m.y == 0.0);
    CHECK(fq.sample({0.7, 1.3, 0.0}).e_field_V_m.z == 0.0);
  }
}

TEST_CASE("tricubic-phi outside the stored domain is the zero field, as trilinear-e",
          "[fields][tricubic]") {
  const int n[3] = {5, 5, 5};
  const FieldData field =
      potential_grid(n, {-2.0, 0.0, 0.0}, 1.0, FieldSymmetry::kMirrorY, wavy_potential);
  const TricubicGridField f = tricubic_view(field.view());
  for (Vec3 r : {Vec3{2.5, 1.0, 1.0}, Vec3{0.0, -4.5, 1.0}, Vec3{0.0, 1.0, -0.1}}) {
    const FieldGradientSample s = f.sample_with_gradient(r);
    CHECK_FALSE(s.value.inside_domain);
    CHECK(s.value.potential_V == 0.0);
    CHECK(norm(s.value.e_field_V_m) == 0.0);
    CHECK(field.view().sample(r).inside_domain == false);
  }
  CHECK(f.sample({2.0, 4.0, 4.0}).inside_domain);  // the far corner is inside, as for trilinear
}

// Largest errors of phi, E and grad E against the analytic debye-sphere field at fixed points
// between 1.5 and 3 body radii, on a full grid of spacing h.
struct Errors {
  double phi_V, e_V_m, grad_e_V_m2;
};

Errors debye_sphere_errors(const DebyeSphereModel& model, double h_m) {
  const std::array<double, 6> extent{-44.0, -16.0, -12.0, 12.0, -12.0, 12.0};
  const FieldData field = generate_synthetic_field(model, full_domain_grid(extent, h_m));
  const TricubicGridField f = tricubic_view(field.view());
  Errors worst{0.0, 0.0, 0.0};
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> ux(-38.0, -22.0), uyz(-6.0, 6.0);
  const double d = 1e-4;  // m: the analytic grad E by central differences of the analytic E
  for (int p = 0; p < 200; ++p) {
    const Vec3 r{ux(rng), uyz(rng), uyz(rng)};
    const FieldPointValue exact = model.evaluate(r);
    const FieldGradientSample s = f.sample_with_gradient(r);
    worst.phi_V = std::max(worst.phi_V, std::fabs(s.value.potential_V - exact.potential_V));
    worst.e_V_m = std::max(worst.e_V_m, norm(s.value.e_field_V_m - exact.e_field_V_m));
    for (int a = 0; a < 3; ++a) {
      const Vec3 de =
          model.evaluate(r + d * axis(a)).e_field_V_m - model.evaluate(r - d * axis(a)).e_field_V_m;
      for (int b = 0; b < 3; ++b)
        worst.grad_e_V_m2 = std::max(
            worst.grad_e_V_m2, std::fabs(s.grad_e_V_m2.m[b][a] - component(de, b) / (2.0 * d)));
    }
  }
  return worst;
}

TEST_CASE("tricubic-phi converges on the analytic debye-sphere field: phi O(h^3), E O(h^2)",
          "[fields][tricubic]") {
  // Catmull-Rom: the interpolation error is O(h^3) (the FD node slopes are second order), the
  // gradient O(h^2) and the Hessian O(h). Measured from h = 1 m to 0.5 m to 0.25 m: orders about
  // 3.0, 2.0 and 1.0 (printed below); asserted with a margin of 0.4.
  const DebyeSphereModel model(nlohmann::json::object(), 14.0);
  const double spacings[3] = {1.0, 0.5, 0.25};
  Errors e[3];
  for (int i = 0; i < 3; ++i)
    e[i] = debye_sphere_errors(model, spacings[i]);
  for (int i = 0; i + 1 < 3; ++i) {
    const double order_phi = std::log2(e[i].phi_V / e[i + 1].phi_V);
    const double order_e = std::log2(e[i].e_V_m / e[i + 1].e_V_m);
    const double order_grad = std::log2(e[i].grad_e_V_m2 / e[i + 1].grad_e_V_m2);
    INFO("h " << spacings[i] << " -> " << spacings[i + 1] << " m: errors phi " << e[i].phi_V
              << " -> " << e[i + 1].phi_V << " V, E " << e[i].e_V_m << " -> " << e[i + 1].e_V_m
              << " V/m, grad E " << e[i].grad_e_V_m2 << " -> " << e[i + 1].grad_e_V_m2
              << " V/m^2; orders " << order_phi << ", " << order_e << ", " << order_grad);
    CHECK(order_phi > 2.6);
    CHECK(order_e > 1.6);
    CHECK(order_grad > 0.6);
    WARN("orders phi " << order_phi << ", E " << order_e << ", grad E " << order_grad);
  }
}

}  // namespace
}  // namespace eglider
