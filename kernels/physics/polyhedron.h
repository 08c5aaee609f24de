#pragma once
// Gravity of a constant-density polyhedron (Werner and Scheeres 1997, Celest. Mech. 65:313) and
// the distance to its surface. Plain data: the arrays are precomputed on the host (facet normals,
// edge dyads) and live in host memory for the CPU backend and in device memory for the GPU.
//
// Werner and Scheeres write U > 0 (U = GM/r far away); eglider's potential is the negative
// energy -U (docs/physics.md), so polyhedron_potential_m2_s2 returns -U while the acceleration
// grad U and the gradient grad grad U keep their signs. r_e, r_f: from the field point to a point
// of edge e (its first vertex) or facet f (its first vertex).
#include <cmath>

#include "kernels/physics/constants.h"
#include "kernels/physics/hd.h"
#include "kernels/physics/vec3.h"

namespace eglider {

// Vertices counterclockwise seen from outside; normal: unit, outward.
struct PolyhedronFacet {
  int v[3];
  Vec3 normal;
};

// E_e = n_A n_e^A^T + n_B n_e^B^T (outward facet normals and outward in-plane edge normals of
// the two facets sharing the edge). It is symmetric, so six entries: xx, xy, xz, yy, yz, zz.
struct PolyhedronEdge {
  int v[2];
  double dyad[6];
};

struct PolyhedronModel {
  const Vec3* vertices_m;
  const PolyhedronFacet* facets;
  const PolyhedronEdge* edges;
  int vertex_count;
  int facet_count;
  int edge_count;
  double g_rho_s2;  // G times the density
};

EGLIDER_HD Vec3 symmetric_dyad_times(const double (&d)[6], Vec3 r) {
  return {d[0] * r.x + d[1] * r.y + d[2] * r.z, d[1] * r.x + d[3] * r.y + d[4] * r.z,
          d[2] * r.x + d[4] * r.y + d[5] * r.z};
}

// Signed solid angle of the facet seen from the field point (r_i = vertex_i - point): 4 pi in
// total from inside a closed outward surface, 0 from outside (van Oosterom and Strackee 1983).
EGLIDER_HD double facet_solid_angle(Vec3 r1, Vec3 r2, Vec3 r3) {
  const double l1 = norm(r1), l2 = norm(r2), l3 = norm(r3);
  const double numerator = dot(r1, cross(r2, r3));
  const double denominator = l1 * l2 * l3 + l1 * dot(r2, r3) + l2 * dot(r3, r1) + l3 * dot(r1, r2);
  return 2.0 * std::atan2(numerator, denominator);
}

// L_e = ln((r_i + r_j + e) / (r_i + r_j - e)) written as 2 atanh(e / (r_i + r_j)): the direct
// form loses the difference r_i + r_j - e to cancellation far from the edge.
EGLIDER_HD double edge_log_factor(Vec3 ri, Vec3 rj) {
  const double e = norm(rj - ri);
  return 2.0 * std::atanh(e / (norm(ri) + norm(rj)));
}

// The sum of the facets' solid angles: 4 pi inside, 0 outside, 2 pi on a facet.
EGLIDER_HD double polyhedron_solid_angle_sum(const PolyhedronModel& p, Vec3 r) {
  double sum = 0.0;
  for (int f = 0; f < p.facet_count; ++f) {
    const PolyhedronFacet& facet = p.facets[f];
    sum += facet_solid_angle(p.vertices_m[facet.v[0]] - r, p.vertices_m[facet.v[1]] - r,
                             p.vertices_m[facet.v[2]] - r);
  }
  return sum;
}

// Laplacian of U (s^-2): -G rho sum_f omega_f, so -4 pi G rho inside and 0 outside.
EGLIDER_HD double polyhedron_laplacian_s2(const PolyhedronModel& p, Vec3 r) {
  return -p.g_rho_s2 * polyhedron_solid_angle_sum(p, r);
}

// Potential energy per unit mass (m^2/s^2), eglider's sign: -U.
EGLIDER_HD double polyhedron_potential_m2_s2(const PolyhedronModel& p, Vec3 r) {
  double edge_sum = 0.0;
  for (int e = 0; e < p.edge_count; ++e) {
    const PolyhedronEdge& edge = p.edges[e];
    const Vec3 ri = p.vertices_m[edge.v[0]] - r;
    const Vec3 rj = p.vertices_m[edge.v[1]] - r;
    edge_sum += dot(ri, symmetric_dyad_times(edge.dyad, ri)) * edge_log_factor(ri, rj);
  }
  double facet_sum = 0.0;
  for (int f = 0; f < p.facet_count; ++f) {
    const PolyhedronFacet& facet = p.facets[f];
    const Vec3 r1 = p.vertices_m[facet.v[0]] - r;
    const double n_r = dot(facet.normal, r1);  // r_f^T F_f r_f with F_f = n n^T
    facet_sum += n_r * n_r *
                 facet_solid_angle(r1, p.vertices_m[facet.v[1]] - r, p.vertices_m[facet.v[2]] - r);
  }
  return -0.5 * p.g_rho_s2 * (edge_sum - facet_sum);
}

// Acceleration grad U (m/s^2).
EGLIDER_HD Vec3 polyhedron_acceleration(const PolyhedronModel& p, Vec3 r) {
  Vec3 edge_sum{0.0, 0.0, 0.0};
  for (int e = 0; e < p.edge_count; ++e) {
    const PolyhedronEdge& edge = p.edges[e];
    const Vec3 ri = p.vertices_m[edge.v[0]] - r;
    const Vec3 rj = p.vertices_m[edge.v[1]] - r;
    edge_sum += edge_log_factor(ri, rj) * symmetric_dyad_times(edge.dyad, ri);
  }
  Vec3 facet_sum{0.0, 0.0, 0.0};
  for (int f = 0; f < p.facet_count; ++f) {
    const PolyhedronFacet& facet = p.facets[f];
    const Vec3 r1 = p.vertices_m[facet.v[0]] - r;
    const double omega =
        facet_solid_angle(r1, p.vertices_m[facet.v[1]] - r, p.vertices_m[facet.v[2]] - r);
    facet_sum += (omega * dot(facet.normal, r1)) * facet.normal;
  }
  return p.g_rho_s2 * (facet_sum - edge_sum);
}

// Gravity-gradient tensor d a_i / d r_j = grad grad U (s^-2), symmetric; its trace is the
// Laplacian.
EGLIDER_HD Mat3 polyhedron_gradient(const PolyhedronModel& p, Vec3 r) {
  double s[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  for (int e = 0; e < p.edge_count; ++e) {
    const PolyhedronEdge& edge = p.edges[e];
    const double l = edge_log_factor(p.vertices_m[edge.v[0]] - r, p.vertices_m[edge.v[1]] - r);
    for (int k = 0; k < 6; ++k)
      s[k] += l * edge.dyad[k];
  }
  for (int f = 0; f < p.facet_count; ++f) {
    const PolyhedronFacet& facet = p.facets[f];
    const double omega = facet_solid_angle(
        p.vertices_m[facet.v[0]] - r, p.vertices_m[facet.v[1]] - r, p.vertices_m[facet.v[2]] - r);
    const Vec3 n = facet.normal;
    s[0] -= omega * n.x * n.x;
    s[1] -= omega * n.x * n.y;
    s[2] -= omega * n.x * n.z;
    s[3] -= omega * n.y * n.y;
    s[4] -= omega * n.y * n.z;
    s[5] -= omega * n.z * n.z;
  }
  const double g = p.g_rho_s2;
  return {{{g * s[0], g * s[1], g * s[2]},
           {g * s[1], g * s[3], g * s[4]},
           {g * s[2], g * s[4], g * s[5]}}};
}

// Squared distance from p to the triangle (a, b, c): the closest point lies in one of the
// triangle's seven Voronoi regions (three vertices, three edges, the interior), told apart by the
// signs of the barycentric numerators.
EGLIDER_HD double point_triangle_distance2(Vec3 p, Vec3 a, Vec3 b, Vec3 c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0.0 && d2 <= 0.0)
    return dot(ap, ap);
  const Vec3 bp = p - b;
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0.0 && d4 <= d3)
    return dot(bp, bp);
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
    const Vec3 q = ap - (d1 / (d1 - d3)) * ab;
    return dot(q, q);
  }
  const Vec3 cp = p - c;
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0.0 && d5 <= d6)
    return dot(cp, cp);
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
    const Vec3 q = ap - (d2 / (d2 - d6)) * ac;
    return dot(q, q);
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && d4 - d3 >= 0.0 && d5 - d6 >= 0.0) {
    const Vec3 q = bp - ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
    return dot(q, q);
  }
  const double inv = 1.0 / (va + vb + vc);
  const Vec3 q = ap - (vb * inv) * ab - (vc * inv) * ac;
  return dot(q, q);
}

// Signed distance to the surface (m): positive outside, negative inside. The magnitude is the
// distance to the nearest facet; the sign is the solid-angle test (sum > 2 pi: inside), which
// holds for any closed outward mesh, convex or not. One pass over the facets: O(facets).
EGLIDER_HD double polyhedron_signed_distance_m(const PolyhedronModel& p, Vec3 r) {
  double nearest2 = 1e300;
  double solid_angle = 0.0;
  for (int f = 0; f < p.facet_count; ++f) {
    const PolyhedronFacet& facet = p.facets[f];
    const Vec3 a = p.vertices_m[facet.v[0]], b = p.vertices_m[facet.v[1]],
               c = p.vertices_m[facet.v[2]];
    const double d2 = point_triangle_distance2(r, a, b, c);
    nearest2 = d2 < nearest2 ? d2 : nearest2;
    solid_angle += facet_solid_angle(a - r, b - r, c - r);
  }
  const double distance = std::sqrt(nearest2);
  return solid_angle > 2.0 * constants::kPi ? -distance : distance;
}

}  // namespace eglider
