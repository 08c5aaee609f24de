#pragma once
// Trilinear interpolation of (E, phi) on a regular grid and the gradient tensor of that
// interpolant, over any node fetch: FP64 arrays on the CPU, texture point fetches on the GPU.
#include "kernels/fields/analytic_fields.h"
#include "kernels/fields/grid_geometry.h"
#include "kernels/physics/hd.h"
#include "kernels/physics/vec3.h"

namespace eglider {

struct NodeValue {
  double e_x, e_y, e_z, phi;
};

struct GridCell {
  int i, j, k;        // lower corner node
  double fx, fy, fz;  // fractions in [0, 1]
  bool inside;
};

// A point this close to a face (in cells) is on it: (112 m + 56 m) / 1.4 m rounds to 120 + 1e-14.
constexpr double kGridFaceTolerance = 1e-9;

// Locates the cell of a mirrored RIC point; points on the upper faces use the last cell with f = 1.
EGLIDER_HD GridCell locate_cell(const GridGeometry& g, Vec3 r_ric_m) {
  const Vec3 u = node_coordinates(g, r_ric_m);
  const double c[3] = {u.x, u.y, u.z};
  int index[3];
  double frac[3];
  bool inside = true;
  for (int a = 0; a < 3; ++a) {
    const double upper = g.nodes[a] - 1;
    inside = inside && c[a] >= -kGridFaceTolerance && c[a] <= upper + kGridFaceTolerance;
    double cell = std::floor(c[a]);
    cell = cell < 0.0 ? 0.0 : (cell > upper - 1.0 ? upper - 1.0 : cell);
    index[a] = static_cast<int>(cell);
    const double f = c[a] - cell;
    frac[a] = f < 0.0 ? 0.0 : (f > 1.0 ? 1.0 : f);
  }
  return {index[0], index[1], index[2], frac[0], frac[1], frac[2], inside};
}

// A field scale factor multiplies E, phi and grad E alike.
EGLIDER_HD FieldSample scaled_sample(FieldSample s, double scale) {
  s.e_field_V_m = scale * s.e_field_V_m;
  s.potential_V *= scale;
  return s;
}
EGLIDER_HD FieldGradientSample scaled_sample(FieldGradientSample s, double scale) {
  s.value = scaled_sample(s.value, scale);
  for (auto& row : s.grad_e_V_m2.m)
    for (double& v : row)
      v *= scale;
  return s;
}

namespace detail {

EGLIDER_HD void accumulate(double (&acc)[4], double w, const NodeValue& n) {
  acc[0] += w * n.e_x;
  acc[1] += w * n.e_y;
  acc[2] += w * n.e_z;
  acc[3] += w * n.phi;
}

}  // namespace detail

// Value and analytic gradient of the trilinear interpolant in one pass over the 8 corners.
template <class Fetch>
EGLIDER_HD FieldGradientSample trilinear_with_gradient(const GridGeometry& g, const Fetch& fetch,
                                                       Vec3 r) {
  const MirroredPoint m = mirror_into_domain(g, r);
  const GridCell cell = locate_cell(g, m.r_ric_m);
  FieldGradientSample out{};
  if (!cell.inside)
    return out;  // zero field, inside_domain = false
  double value[4] = {0, 0, 0, 0}, d_dx[4] = {0, 0, 0, 0}, d_dy[4] = {0, 0, 0, 0},
         d_dz[4] = {0, 0, 0, 0};
  for (int c = 0; c < 8; ++c) {
    const int di = c & 1, dj = (c >> 1) & 1, dk = (c >> 2) & 1;
    const double wx = di ? cell.fx : 1.0 - cell.fx;
    const double wy = dj ? cell.fy : 1.0 - cell.fy;
    const double wz = dk ? cell.fz : 1.0 - cell.fz;
    const double sx = di ? 1.0 : -1.0, sy = dj ? 1.0 : -1.0, sz = dk ? 1.0 : -1.0;
    const NodeValue node = fetch(cell.i + di, cell.j + dj, cell.k + dk);
    detail::accumulate(value, wx * wy * wz, node);
    detail::accumulate(d_dx, sx * wy * wz / g.spacing_m.x, node);
    detail::accumulate(d_dy, wx * sy * wz / g.spacing_m.y, node);
    detail::accumulate(d_dz, wx * wy * sz / g.spacing_m.z, node);
  }
  // On a mirror plane (within kMirrorPlaneTolerance_cells) the mirrored interpolant has a kink:
  // take the mean of both one-sided derivatives, which is 0 for components even about the plane
  // (E_x, phi and the other transverse component) and the stored slope for the odd one.
  if (mirrors_y(g.symmetry) && on_mirror_plane(r.y, g.spacing_m.y))
    d_dy[0] = d_dy[2] = d_dy[3] = 0.0;
  if (mirrors_z(g.symmetry) && on_mirror_plane(r.z, g.spacing_m.z))
    d_dz[0] = d_dz[1] = d_dz[3] = 0.0;
  const double s[3] = {1.0, m.sign_y, m.sign_z};
  out.value = {{value[0], s[1] * value[1], s[2] * value[2]}, value[3], true};
  const double raw[3][3] = {
      {d_dx[0], d_dy[0], d_dz[0]}, {d_dx[1], d_dy[1], d_dz[1]}, {d_dx[2], d_dy[2], d_dz[2]}};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      out.grad_e_V_m2.m[i][j] = s[i] * s[j] * 0.5 * (raw[i][j] + raw[j][i]);
  return out;
}

template <class Fetch>
EGLIDER_HD FieldSample trilinear_sample(const GridGeometry& g, const Fetch& fetch, Vec3 r) {
  const MirroredPoint m = mirror_into_domain(g, r);
  const GridCell cell = locate_cell(g, m.r_ric_m);
  if (!cell.inside)
    return {{0.0, 0.0, 0.0}, 0.0, false};
  double value[4] = {0, 0, 0, 0};
  for (int c = 0; c < 8; ++c) {
    const int di = c & 1, dj = (c >> 1) & 1, dk = (c >> 2) & 1;
    const double w = (di ? cell.fx : 1.0 - cell.fx) * (dj ? cell.fy : 1.0 - cell.fy) *
                     (dk ? cell.fz : 1.0 - cell.fz);
    detail::accumulate(value, w, fetch(cell.i + di, cell.j + dj, cell.k + dk));
  }
  return {{value[0], m.sign_y * value[1], m.sign_z * value[2]}, value[3], true};
}

}  // namespace eglider
