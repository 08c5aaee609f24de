// Polyhedron gravity of a homogeneous cube against two independent references: the published test
// points of physics_refs.md 4b (a line-integral method, Tsoulis, not Werner-Scheeres) and the
// closed-form potential of a rectangular prism (Nagy 1966; written here from the formula), at
// points outside, inside and near the cube.
#include <catch2/catch.hpp>

#include <cmath>

#include "kernels/physics/polyhedron.h"
#include "tests/shape/shape_test_support.h"

namespace eglider {
namespace {

using test::kG;

// Nagy's prism: U = G rho sum over the 8 corners (s_x s_y s_z, + for an upper bound) of
// F(x, y, z), with (x, y, z) the corner minus the field point and
// F = x y ln(z + r) + y z ln(x + r) + z x ln(y + r)
//     - x^2/2 atan(y z / (x r)) - y^2/2 atan(z x / (y r)) - z^2/2 atan(x y / (z r)).
// dF/dx = y ln(z + r) + z ln(y + r) - x atan(y z / (x r)); the field point enters with a minus,
// so g = -G rho sum s grad F.
struct PrismGravity {
  double potential;
  Vec3 acceleration;
};

PrismGravity prism_gravity(Vec3 h, double density, Vec3 p) {
  long double u = 0.0L, gx = 0.0L, gy = 0.0L, gz = 0.0L;
  for (int corner = 0; corner < 8; ++corner) {
    const long double x = ((corner & 1) ? h.x : -h.x) - p.x;
    const long double y = ((corner & 2) ? h.y : -h.y) - p.y;
    const long double z = ((corner & 4) ? h.z : -h.z) - p.z;
    const int sign = ((corner & 1) ? 1 : -1) * ((corner & 2) ? 1 : -1) * ((corner & 4) ? 1 : -1);
    const long double r = std::sqrt(x * x + y * y + z * z);
    const long double f = x * y * std::log(z + r) + y * z * std::log(x + r) +
                          z * x * std::log(y + r) - 0.5L * x * x * std::atan(y * z / (x * r)) -
                          0.5L * y * y * std::atan(z * x / (y * r)) -
                          0.5L * z * z * std::atan(x * y / (z * r));
    u += sign * f;
    gx -= sign * (y * std::log(z + r) + z * std::log(y + r) - x * std::atan(y * z / (x * r)));
    gy -= sign * (z * std::log(x + r) + x * std::log(z + r) - y * std::atan(z * x / (y * r)));
    gz -= sign * (x * std::log(y + r) + y * std::log(x + r) - z * std::atan(x * y / (z * r)));
  }
  const double g_rho = kG * density;
  return {static_cast<double>(g_rho * u),
          {static_cast<double>(g_rho * gx), static_cast<double>(g_rho * gy),
           static_cast<double>(g_rho * gz)}};
}

double relative_error(Vec3 a, Vec3 b) {
  return norm(a - b) / norm(b);
}

TEST_CASE("Cube potential and acceleration at the published test points", "[polyhedron]") {
  // physics_refs.md 4b: vertices (+-1, +-1, +-1), sigma = 1 kg/m^3, G = 6.67430e-11; U > 0.
  struct Point {
    Vec3 r;
    double u;
    Vec3 g;
  };
  const Point points[] = {
      {{-5, -5, -5},
       6.16562723600017e-11,
       {4.11088282102974e-12, 4.11088282102974e-12, 4.11088282102974e-12}},
      {{-5, 0, -5}, 7.55127549448906e-11, {7.55192567215746e-12, 0.0, 7.55192567215746e-12}},
      {{-2, -2, -5},
       9.29475918927694e-11,
       {5.62728837169691e-12, 5.62728837169691e-12, 1.40875942306802e-11}},
  };
  const PolyhedronData cube = build_polyhedron(test::box_mesh({1.0, 1.0, 1.0}));
  const PolyhedronModel model = polyhedron_view(cube, 1.0);
  for (const Point& p : points) {
    INFO("point (" << p.r.x << ", " << p.r.y << ", " << p.r.z << ")");
    // eglider's potential is -U.
    CHECK(-polyhedron_potential_m2_s2(model, p.r) == Approx(p.u).epsilon(1e-12));
    CHECK(relative_error(polyhedron_acceleration(model, p.r), p.g) < 1e-12);
  }
}

TEST_CASE("Box gravity matches the closed-form prism inside, near and far", "[polyhedron]") {
  const Vec3 h{1.5, 1.0, 0.6};
  const double density = 2000.0;
  const PolyhedronData box = build_polyhedron(test::box_mesh(h));
  const PolyhedronModel model = polyhedron_view(box, density);
  const Vec3 points[] = {{0.3, -0.2, 0.1}, {-1.2, 0.7, -0.5}, {2.0, 0.3, 0.2},
                         {0.1, -1.4, 0.9}, {7.0, -3.0, 4.0},  {-40.0, 25.0, 60.0}};
  double worst_u = 0.0, worst_g = 0.0;
  for (const Vec3& r : points) {
    INFO("point (" << r.x << ", " << r.y << ", " << r.z << ")");
    const PrismGravity ref = prism_gravity(h, density, r);
    const double du =
        std::fabs(-polyhedron_potential_m2_s2(model, r) - ref.potential) / std::fabs(ref.potential);
    const double dg = relative_error(polyhedron_acceleration(model, r), ref.acceleration);
    worst_u = std::max(worst_u, du);
    worst_g = std::max(worst_g, dg);
    CHECK(du < 1e-12);
    CHECK(dg < 1e-11);
  }
  WARN("box vs prism closed form: worst relative error U " << worst_u << ", g " << worst_g);
}

TEST_CASE("The Laplacian is -4 pi G rho inside and 0 outside", "[polyhedron]") {
  const double density = 1500.0;
  const PolyhedronData box = build_polyhedron(test::box_mesh({1.5, 1.0, 0.6}));
  const PolyhedronData binary =
      build_polyhedron(contact_binary_mesh({{12.0, 10.0, 9.0}, {9.0, 8.0, 7.0}, 16.0}, 16, 24));
  const double inside = -4.0 * constants::kPi * kG * density;
  struct Case {
    const PolyhedronData* shape;
    Vec3 r;
    bool is_inside;
  };
  // The binary (centroid moved to the origin, about 2.9 m toward the larger lobe): both lobes,
  // the neck, just above the neck, and far away.
  const Case cases[] = {{&box, {0.0, 0.0, 0.0}, true},      {&box, {1.4, -0.9, 0.5}, true},
                        {&box, {1.6, 0.0, 0.0}, false},     {&box, {5.0, 5.0, -5.0}, false},
                        {&binary, {-8.0, 0.0, 0.0}, true},  {&binary, {9.0, 2.0, 1.0}, true},
                        {&binary, {0.5, 0.0, 0.0}, true},   {&binary, {0.5, 0.0, 9.5}, false},
                        {&binary, {0.0, 40.0, 0.0}, false}, {&binary, {-30.0, 0.0, 0.0}, false}};
  for (const Case& c : cases) {
    const PolyhedronModel model = polyhedron_view(*c.shape, density);
    INFO("point (" << c.r.x << ", " << c.r.y << ", " << c.r.z << ") of " << c.shape->source);
    const double laplacian = polyhedron_laplacian_s2(model, c.r);
    CHECK(laplacian == Approx(c.is_inside ? inside : 0.0).margin(1e-12 * std::fabs(inside)));
    // The gradient tensor's trace is the same Laplacian.
    CHECK(trace(polyhedron_gradient(model, c.r)) ==
          Approx(laplacian).margin(1e-9 * std::fabs(inside)));
    CHECK((polyhedron_signed_distance_m(model, c.r) < 0.0) == c.is_inside);
  }
}

TEST_CASE("The signed distance to a box is the distance to its nearest face, edge or corner",
          "[polyhedron]") {
  const PolyhedronData box = build_polyhedron(test::box_mesh({1.0, 2.0, 3.0}));
  const PolyhedronModel model = polyhedron_view(box, 1.0);
  CHECK(polyhedron_signed_distance_m(model, {3.0, 0.5, 0.5}) == Approx(2.0).epsilon(1e-14));
  CHECK(polyhedron_signed_distance_m(model, {0.2, 0.1, -2.5}) == Approx(-0.5).epsilon(1e-14));
  CHECK(polyhedron_signed_distance_m(model, {2.0, 3.0, 0.0}) ==
        Approx(std::sqrt(2.0)).epsilon(1e-14));
  CHECK(polyhedron_signed_distance_m(model, {2.0, 4.0, 5.0}) == Approx(3.0).epsilon(1e-14));
}

}  // namespace
}  // namespace eglider
