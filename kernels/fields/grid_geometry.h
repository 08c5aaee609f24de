#pragma once
// Placement of a regular Cartesian field grid in RIC, and its mirror symmetry.
// Node (i, j, k) sits at grid coordinates grid_origin + (i, j, k) * spacing; the body centre sits
// at body_center_grid, so RIC r = grid coordinates - body_center_grid.
#include <cmath>

#include "kernels/physics/hd.h"
#include "kernels/physics/vec3.h"

namespace eglider {

// Mirror planes are the RIC planes y = 0 and z = 0 through the body centre. Mirroring about y = 0
// flips E_y (phi even); about z = 0 flips E_z. kQuarterYZ is the study's grid (y >= 0, z >= 0).
enum class FieldSymmetry : int { kNone = 0, kMirrorY = 1, kMirrorZ = 2, kQuarterYZ = 3 };

EGLIDER_HD bool mirrors_y(FieldSymmetry s) {
  return s == FieldSymmetry::kMirrorY || s == FieldSymmetry::kQuarterYZ;
}
EGLIDER_HD bool mirrors_z(FieldSymmetry s) {
  return s == FieldSymmetry::kMirrorZ || s == FieldSymmetry::kQuarterYZ;
}

struct GridGeometry {
  int nodes[3];  // nx, ny, nz
  Vec3 spacing_m;
  Vec3 grid_origin_m;       // grid coordinates of node (0, 0, 0)
  Vec3 body_center_grid_m;  // grid coordinates of the body centre (the study: (56, 0, 0))
  FieldSymmetry symmetry;
};

// A point this close to a mirror plane, in cells, is on it. The mirrored interpolant has a kink
// there, and its gradient is taken as the mean of both one-sided slopes; a point a rounding error
// off the plane (y = 1e-12 m from a trajectory or a root search) must get that same gradient,
// not the one-sided slope of the side it landed on.
constexpr double kMirrorPlaneTolerance_cells = 1e-9;

EGLIDER_HD bool on_mirror_plane(double coordinate_m, double spacing_m) {
  return std::fabs(coordinate_m) <= kMirrorPlaneTolerance_cells * spacing_m;
}

// Where r lands in the stored domain once mirrored, and which E components flip sign.
struct MirroredPoint {
  Vec3 r_ric_m;
  double sign_y;  // -1 when E_y (and G_e entries with one y index) flip
  double sign_z;
};

EGLIDER_HD MirroredPoint mirror_into_domain(const GridGeometry& g, Vec3 r) {
  MirroredPoint p{r, 1.0, 1.0};
  if (mirrors_y(g.symmetry) && r.y < 0.0) {
    p.r_ric_m.y = -r.y;
    p.sign_y = -1.0;
  }
  if (mirrors_z(g.symmetry) && r.z < 0.0) {
    p.r_ric_m.z = -r.z;
    p.sign_z = -1.0;
  }
  return p;
}

// Continuous node coordinates (0 .. n-1 inside) of a RIC point already mirrored into the domain.
EGLIDER_HD Vec3 node_coordinates(const GridGeometry& g, Vec3 r_ric_m) {
  const Vec3 grid = r_ric_m + g.body_center_grid_m - g.grid_origin_m;
  return {grid.x / g.spacing_m.x, grid.y / g.spacing_m.y, grid.z / g.spacing_m.z};
}

// Signed distance (m) from a mirrored RIC point to the boundary of the stored box, positive
// inside: the event function for outside = "error". A mirrored axis starts on its mirror plane
// (the loaders check this), so only its far face bounds the domain.
EGLIDER_HD double domain_distance_m(const GridGeometry& g, Vec3 r_ric_m) {
  const Vec3 grid = r_ric_m + g.body_center_grid_m - g.grid_origin_m;
  const double c[3] = {grid.x, grid.y, grid.z};
  const double h[3] = {g.spacing_m.x, g.spacing_m.y, g.spacing_m.z};
  const bool mirrored[3] = {false, mirrors_y(g.symmetry), mirrors_z(g.symmetry)};
  double distance = 1e300;
  for (int a = 0; a < 3; ++a) {
    const double extent = h[a] * (g.nodes[a] - 1);
    distance = std::fmin(distance, extent - c[a]);
    if (!mirrored[a])
      distance = std::fmin(distance, c[a]);
  }
  return distance;
}

}  // namespace eglider
