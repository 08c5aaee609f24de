// The tricubic Hermite interpolant of phi and E (kernels/fields/tricubic.h,
// fields/tricubic_nodes.h): it takes the stored phi and E at the nodes; E = -grad phi and grad E =
// -grad grad phi of the one interpolant (against finite differences); C1 across cell faces;
// exactness on cubics; the mirror planes; and its convergence order on the analytic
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
#include "fields/tricubic_nodes.h"
#include "kernels/fields/tricubic_grid_field.h"

namespace eglider {
namespace {

using Potential = std::function<double(Vec3)>;

// -d phi / d(axis) by the five-point difference over 1e-3 m: exact for polynomials of degree 4,
// else in error by ~1e-13 |phi^(5)| (negligible against every tolerance below).
double minus_derivative(const Potential& phi, Vec3 r, Vec3 along) {
  const double d = 1e-3;
  return -(phi(r - 2.0 * d * along) - 8.0 * phi(r - d * along) + 8.0 * phi(r + d * along) -
           phi(r + 2.0 * d * along)) /
         (12.0 * d);
}

// A grid whose RIC box is [lo, lo + h (n - 1)] per axis (body centre at the RIC origin), with
// phi(r) and E = -grad phi at every node.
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
      for (int i = 0; i < n[0]; ++i) {
        const Vec3 r = lo_m + Vec3{h_m * i, h_m * j, h_m * k};
        double* node = &field.nodes[4ull * (i + n[0] * (j + static_cast<long long>(n[1]) * k))];
        node[0] = minus_derivative(phi, r, {1.0, 0.0, 0.0});
        node[1] = minus_derivative(phi, r, {0.0, 1.0, 0.0});
        node[2] = minus_derivative(phi, r, {0.0, 0.0, 1.0});
        node[3] = phi(r);
      }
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
    const TricubicNodes nodes =
        make_tricubic_nodes(potential_grid(n, lo, 1.0, symmetry, wavy_potential));
    const TricubicGridField f = nodes.view();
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

TEST_CASE("tricubic-phi takes the stored phi and E at every node, mirrored grids included",
          "[fields][tricubic]") {
  const int n[3] = {7, 6, 5};
  for (FieldSymmetry symmetry : {FieldSymmetry::kNone, FieldSymmetry::kQuarterYZ}) {
    const FieldData field = potential_grid(n, {-3.0, 0.0, 0.0}, 0.5, symmetry, wavy_potential);
    const TricubicNodes nodes = make_tricubic_nodes(field);
    const bool quarter = symmetry == FieldSymmetry::kQuarterYZ;
    double worst_phi = 0.0, worst_e = 0.0;
    for (int k = 0; k < n[2]; ++k)
      for (int j = 0; j < n[1]; ++j)
        for (int i = 0; i < n[0]; ++i) {
          const double* stored = &field.nodes[4 * (i + n[0] * (j + n[1] * k))];
          const FieldSample s =
              nodes.view().sample(Vec3{-3.0, 0.0, 0.0} + 0.5 * Vec3{1.0 * i, 1.0 * j, 1.0 * k});
          worst_phi = std::max(worst_phi, std::fabs(s.potential_V - stored[3]));
          worst_e = std::max(worst_e, std::fabs(s.e_field_V_m.x - stored[0]));
          // phi is even across a mirror plane: the normal component is 0 on it, whatever the
          // file holds there.
          const double e_y = quarter && j == 0 ? 0.0 : stored[1];
          const double e_z = quarter && k == 0 ? 0.0 : stored[2];
          worst_e = std::max(
              {worst_e, std::fabs(s.e_field_V_m.y - e_y), std::fabs(s.e_field_V_m.z - e_z)});
        }
    CHECK(worst_phi < 1e-14);  // phi of order 5 V: the stored value times weights 1 and 0
    CHECK(worst_e < 1e-14);
  }
}

TEST_CASE("tricubic-phi: phi and E are continuous across cell faces, the Hessian is not",
          "[fields][tricubic]") {
  const int n[3] = {10, 10, 10};
  const TricubicNodes nodes = make_tricubic_nodes(
      potential_grid(n, {-4.5, -4.5, -4.5}, 1.0, FieldSymmetry::kNone, wavy_potential));
  const TricubicGridField f = nodes.view();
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
  CHECK(largest_hessian_jump > 1e-4);
}

// A polynomial of total degree up to 3 (20 terms). The Hermite cubic spans it, its E is what the
// nodes store, and every difference that makes the mixed derivatives (central, and second-order
// one-sided at the faces) is exact on it, so the interpolant is the polynomial itself.
struct Cubic {
  double a[4][4][4];  // a[i][j][k] multiplies x^i y^j z^k, i + j + k <= 3
  static double power(double x, int n, int derivative) {
    if (n < derivative)
      return 0.0;
    double c = 1.0;
    for (int d = 0; d < derivative; ++d)
      c *= n - d;
    return c * std::pow(x, n - derivative);
  }
  // d^(dx + dy + dz) phi / dx^dx dy^dy dz^dz at r.
  double derivative(Vec3 r, int dx, int dy, int dz) const {
    double v = 0.0;
    for (int i = 0; i <= 3; ++i)
      for (int j = 0; i + j <= 3; ++j)
        for (int k = 0; i + j + k <= 3; ++k)
          v += a[i][j][k] * power(r.x, i, dx) * power(r.y, j, dy) * power(r.z, k, dz);
    return v;
  }
};

Cubic random_cubic(unsigned seed) {
  Cubic c{};
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (auto& plane : c.a)
    for (auto& row : plane)
      for (double& x : row)
        x = u(rng);
  return c;
}

void check_reproduces(const Cubic& q, const TricubicGridField& f, const std::vector<Vec3>& points) {
  // Values are of order 10 on the boxes below; 1e-10 relative covers the five-point E's rounding.
  for (Vec3 r : points) {
    const FieldGradientSample s = f.sample_with_gradient(r);
    REQUIRE(s.value.inside_domain);
    CHECK(s.value.potential_V == Approx(q.derivative(r, 0, 0, 0)).epsilon(1e-10).margin(1e-9));
    for (int p = 0; p < 3; ++p) {
      const int dp[3] = {p == 0, p == 1, p == 2};
      CHECK(component(s.value.e_field_V_m, p) ==
            Approx(-q.derivative(r, dp[0], dp[1], dp[2])).epsilon(1e-9).margin(1e-9));
      for (int k = 0; k < 3; ++k) {
        const int d[3] = {dp[0] + (k == 0), dp[1] + (k == 1), dp[2] + (k == 2)};
        CHECK(s.grad_e_V_m2.m[p][k] ==
              Approx(-q.derivative(r, d[0], d[1], d[2])).epsilon(1e-8).margin(1e-8));
      }
    }
  }
}

TEST_CASE("tricubic-phi reproduces cubics exactly, up to the outer faces", "[fields][tricubic]") {
  const Cubic q = random_cubic(11);
  const Potential phi = [&](Vec3 r) { return q.derivative(r, 0, 0, 0); };
  const int n[3] = {9, 7, 6};
  const TricubicNodes nodes =
      make_tricubic_nodes(potential_grid(n, {-2.0, -1.5, -1.25}, 0.5, FieldSymmetry::kNone, phi));
  // Interior cells, the first and last cell of every axis, and points on the outer faces.
  check_reproduces(q, nodes.view(),
                   {{0.3, -0.7, 0.6},
                    {-1.95, 1.45, -1.2},
                    {1.99, -1.4, 1.25},
                    {2.0, 1.5, -1.25},
                    {-2.0, -1.5, 1.25},
                    {-1.75, 0.0, 0.125}});
  SECTION("an axis of 2 nodes: exact while the mixed terms are linear along it") {
    // First differences along z are exact for the x and y slopes when they are linear in z.
    Cubic thin_q = random_cubic(12);
    for (int i = 0; i <= 3; ++i)
      for (int j = 0; i + j <= 3; ++j)
        for (int k = 2; i + j + k <= 3; ++k)
          if (i + j > 0)
            thin_q.a[i][j][k] = 0.0;
    const int thin[3] = {6, 5, 2};
    const TricubicNodes slab =
        make_tricubic_nodes(potential_grid(thin, {-1.25, -1.0, -0.5}, 0.5, FieldSymmetry::kNone,
                                           [&](Vec3 r) { return thin_q.derivative(r, 0, 0, 0); }));
    check_reproduces(thin_q, slab.view(),
                     {{0.3, -0.7, -0.3}, {-1.2, 0.95, -0.5}, {1.25, 1.0, 0.0}});
  }
}

TEST_CASE("tricubic-phi on a mirrored grid equals the interpolant of the whole symmetric grid",
          "[fields][tricubic]") {
  // phi even in y and z. The quarter grid stores y, z >= 0; its differences across each mirror
  // plane read the mirrored nodes, so it must agree with the same interpolation on the unfolded
  // grid (which has real nodes there) to rounding, on both sides of the planes, with E_y, E_z odd.
  const Potential even = [](Vec3 r) {
    return 4.0 * std::cos(0.4 * r.y) * std::exp(-0.1 * r.z * r.z) * std::sin(0.3 * r.x + 1.0);
  };
  const int half[3] = {8, 6, 5}, whole[3] = {8, 11, 9};
  const TricubicNodes quarter = make_tricubic_nodes(
      potential_grid(half, {-3.5, 0.0, 0.0}, 1.0, FieldSymmetry::kQuarterYZ, even));
  const TricubicNodes full = make_tricubic_nodes(
      potential_grid(whole, {-3.5, -5.0, -4.0}, 1.0, FieldSymmetry::kNone, even));
  const TricubicGridField fq = quarter.view(), ff = full.view();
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
  CHECK(worst < 1e-12);  // the five-point E of the two grids differs by rounding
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
  const TricubicNodes nodes = make_tricubic_nodes(field);
  const TricubicGridField f = nodes.view();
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
  const TricubicNodes nodes =
      make_tricubic_nodes(generate_synthetic_field(model, full_domain_grid(extent, h_m)));
  const TricubicGridField f = nodes.view();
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

TEST_CASE("tricubic-phi converges on the analytic debye-sphere field: phi O(h^4), E O(h^3)",
          "[fields][tricubic]") {
  // Cubic Hermite interpolation with exact slopes: error O(h^4) in the value, O(h^3) in the
  // gradient, O(h^2) in the Hessian; the mixed derivatives, second-order differences of E,
  // enter multiplied by h^2, so they keep these orders. Measured from h = 1 m to 0.5 m to 0.25 m
  // (printed below); asserted with a margin of 0.6.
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
    CHECK(order_phi > 3.4);
    CHECK(order_e > 2.4);
    CHECK(order_grad > 1.4);
    WARN("orders phi " << order_phi << ", E " << order_e << ", grad E " << order_grad);
  }
}

}  // namespace
}  // namespace eglider
