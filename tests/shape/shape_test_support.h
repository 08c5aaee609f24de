#pragma once
// Shapes for the polyhedron tests, built in the test (not read from files): a rectangular box and
// the generated ellipsoid and contact binary through eglider's own mesh builder.
#include <array>
#include <cmath>

#include "host/model/shape_generate.h"
#include "host/model/shape_mesh.h"
#include "kernels/physics/constants.h"

namespace eglider::test {

constexpr double kG = constants::kGravitationalConstant_m3_kg_s2;

// The box [-hx, hx] x [-hy, hy] x [-hz, hz], 12 triangles; each triangle's order is flipped where
// needed so that its normal points away from the centre (the box is convex).
inline ShapeMesh box_mesh(Vec3 h) {
  ShapeMesh mesh{"box", {}, {}, {}};
  for (int i = 0; i < 8; ++i)
    mesh.vertices_m.push_back({(i & 1) ? h.x : -h.x, (i & 2) ? h.y : -h.y, (i & 4) ? h.z : -h.z});
  // Each face: the four corners with one coordinate bit fixed, in cyclic order.
  const int faces[6][4] = {{0, 2, 6, 4}, {1, 3, 7, 5}, {0, 1, 5, 4},
                           {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 5, 7, 6}};
  for (const auto& q : faces)
    for (const std::array<int, 3> t :
         {std::array<int, 3>{q[0], q[1], q[2]}, std::array<int, 3>{q[0], q[2], q[3]}}) {
      const Vec3 a = mesh.vertices_m[t[0]], b = mesh.vertices_m[t[1]], c = mesh.vertices_m[t[2]];
      const bool outward = dot(cross(b - a, c - a), a + b + c) > 0.0;
      mesh.facets.push_back(outward ? t : std::array<int, 3>{t[0], t[2], t[1]});
    }
  mesh.facet_lines.assign(mesh.facets.size(), 0);
  return mesh;
}

}  // namespace eglider::test
