// The flat-facet SRP law (study eq. 24, facet_srp_force_N) summed over finely faceted spheres
// converges to the cannonball force (eq. 25) with its 13/9 diffuse factor (physics_refs.md
// section 3: "Sphere: the 13/9 factor is correct").
#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <vector>

#include "kernels/physics/srp.h"
#include "tests/physics/physics_test_support.h"

namespace eglider {
namespace {

using test::report;

using Triangle = std::array<Vec3, 3>;

Vec3 normalized(Vec3 v) {
  return (1.0 / norm(v)) * v;
}

// Geodesic sphere of radius 1: an icosahedron with each face split into 4 `levels` times, the new
// vertices pushed onto the sphere. 20 * 4^levels flat triangles.
std::vector<Triangle> icosphere(int levels) {
  const double p = (1.0 + std::sqrt(5.0)) / 2.0;
  const Vec3 v[12] = {{-1, p, 0},  {1, p, 0},  {-1, -p, 0}, {1, -p, 0}, {0, -1, p},  {0, 1, p},
                      {0, -1, -p}, {0, 1, -p}, {p, 0, -1},  {p, 0, 1},  {-p, 0, -1}, {-p, 0, 1}};
  const int f[20][3] = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                        {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                        {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                        {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  std::vector<Triangle> tris;
  for (const auto& face : f)
    tris.push_back({normalized(v[face[0]]), normalized(v[face[1]]), normalized(v[face[2]])});
  for (int level = 0; level < levels; ++level) {
    std::vector<Triangle> next;
    next.reserve(4 * tris.size());
    for (const Triangle& t : tris) {
      const Vec3 ab = normalized(t[0] + t[1]), bc = normalized(t[1] + t[2]),
                 ca = normalized(t[2] + t[0]);
      next.push_back({t[0], ab, ca});
      next.push_back({ab, t[1], bc});
      next.push_back({ca, bc, t[2]});
      next.push_back({ab, bc, ca});
    }
    tris.swap(next);
  }
  return tris;
}

// Sum of eq. 24 over the facets: exact flat-facet area and outward normal of each triangle.
Vec3 faceted_force(const std::vector<Triangle>& tris, double radius, double pressure, Vec3 sun,
                   OpticalCoefficients c) {
  Vec3 total{0.0, 0.0, 0.0};
  for (const Triangle& t : tris) {
    Vec3 n = cross(t[1] - t[0], t[2] - t[0]);
    const double twice_area = norm(n);
    n = (1.0 / twice_area) * n;
    if (dot(n, t[0] + t[1] + t[2]) < 0.0)
      n = -n;  // outward (the mesh is star-shaped)
    total += facet_srp_force_N(pressure, 0.5 * twice_area * radius * radius, n, sun, c);
  }
  return total;
}

struct OpticsCase {
  const char* name;
  OpticalCoefficients c;
  double expected_factor;  // C_ps + 13/9 C_pd + C_pa, written out independently
};

TEST_CASE("Faceted sphere SRP converges to the cannonball force", "[srp]") {
  const OpticsCase cases[] = {{"absorbing", {1.0, 0.0, 0.0}, 1.0},
                              {"specular", {0.0, 1.0, 0.0}, 1.0},
                              {"diffuse", {0.0, 0.0, 1.0}, 13.0 / 9.0},
                              // physics-notes.md reference spacecraft: 0.14 / 0.43 / 0.43
                              {"study mix", {0.14, 0.43, 0.43}, 0.14 + 0.43 + 13.0 / 9.0 * 0.43}};
  // Reference spacecraft radius 0.065 m; P = 1361 / c at 1 AU (physics_refs.md section 3).
  const double radius = 0.065;
  const double pressure = 1361.0 / 299792458.0;
  // Sun along -x (the RIC convention) and a generic direction that breaks the mesh symmetry.
  const Vec3 suns[2] = {sun_direction_ric(), normalized({-0.3, 0.8, 0.52})};
  std::vector<std::vector<Triangle>> meshes;
  const int levels[] = {3, 4, 5, 6};  // 1280 .. 81920 facets
  for (int level : levels)
    meshes.push_back(icosphere(level));

  for (const auto& oc : cases) {
    CHECK(cannonball_factor(oc.c) == Approx(oc.expected_factor).epsilon(1e-15));
    for (const Vec3& sun : suns) {
      // Eq. 25: F = -(Phi/c) pi R^2 (C_ps + 13/9 C_pd + C_pa) s.
      const Vec3 cannonball =
          (-pressure * constants::kPi * radius * radius * oc.expected_factor) * sun;
      double errors[4];
      for (int i = 0; i < 4; ++i) {
        const Vec3 f = faceted_force(meshes[i], radius, pressure, sun, oc.c);
        errors[i] = norm(f - cannonball) / norm(cannonball);
        report("[srp] %-9s sun (%.2f, %.2f, %.2f): %6zu facets rel err %.3e", oc.name, sun.x, sun.y,
               sun.z, meshes[i].size(), errors[i]);
      }
      INFO(oc.name << " sun (" << sun.x << ", " << sun.y << ", " << sun.z << ") errors "
                   << errors[0] << " " << errors[1] << " " << errors[2] << " " << errors[3]);
      // The inscribed polyhedron's error is O(h^2) in the edge length h (its projected area and
      // facet tilts; the terminator facets add O(h^2) too): each level halves h, so the error
      // must drop by about 4 (measured 3.8-4.0; asserted > 3.5) ...
      for (int i = 1; i < 4; ++i)
        CHECK(errors[i - 1] / errors[i] > 3.5);
      // ... and be small at 81920 facets (h/R = 0.016): measured 7.5e-5 .. 8.0e-5 for every
      // optical mix and both Sun directions, asserted < 2e-4 (the brief's 1e-3, tightened).
      // A wrong diffuse coefficient in eq. 24 (e.g. 13/9 -> 4/3) would leave ~8e-2.
      CHECK(errors[3] < 2e-4);
    }
  }
}

TEST_CASE("Facet law for single plates", "[srp]") {
  const double p = 4.53980733564685e-6;  // physics_refs.md section 3: P(1 AU) = 1361/c, N/m^2
  const Vec3 sun = sun_direction_ric();
  // Normal incidence on a plate facing the Sun, n = s: F = -P A [(2 C_s + 2/3 C_d) + C_d + C_a] s
  // (Montenbruck & Gill form of physics_refs.md section 3 with cos = 1).
  const OpticalCoefficients mix{0.14, 0.43, 0.43};
  const Vec3 f = facet_srp_force_N(p, 2.0, sun, sun, mix);
  const double magnitude = p * 2.0 * (2.0 * 0.43 + 2.0 / 3.0 * 0.43 + 0.43 + 0.14);
  CHECK(f.x == Approx(magnitude).epsilon(1e-15));  // +x: pushed away from the Sun
  CHECK(f.y == 0.0);
  CHECK(f.z == 0.0);
  // Perfect mirror at 60 degrees: force 2 P A cos^2 along -n (physics_refs.md plate law with
  // C_s = 1: F = -P A cos [2 cos n]).
  const Vec3 n60{-0.5, std::sqrt(3.0) / 2.0, 0.0};
  const Vec3 mirror = facet_srp_force_N(p, 1.0, n60, sun, {0.0, 1.0, 0.0});
  const Vec3 expected = (-2.0 * p * 0.25) * n60;
  CHECK(norm(mirror - expected) < 1e-15 * norm(expected));
  // Facing away from the Sun (cos <= 0): no force.
  const Vec3 back = facet_srp_force_N(p, 1.0, -sun, sun, mix);
  CHECK(norm(back) == 0.0);
  const Vec3 edge_on = facet_srp_force_N(p, 1.0, {0.0, 1.0, 0.0}, sun, mix);
  CHECK(norm(edge_on) == 0.0);
}

}  // namespace
}  // namespace eglider
