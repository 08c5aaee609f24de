#pragma once
// Tricubic (Catmull-Rom tensor) interpolation of phi alone, with its exact gradient and Hessian:
// E = -grad phi and grad E = -grad grad phi hold for the interpolant itself, so U, grad U and the
// Hessian of the analyses are one function and its derivatives (docs/interpolation.md).
// Each axis is the cubic Hermite spline whose node slopes are central differences of phi; the
// tensor product over the 4 x 4 x 4 nodes around the cell is C1 across every face.
// Beyond an outer face the stencil's missing node is the quadratic extrapolation of the three
// inside it (p[-1] = 3 p[0] - 3 p[1] + p[2]: the slope there is the second-order one-sided
// difference, and quadratics stay exact up to the face); an axis of 2 nodes extrapolates linearly.
// Across a mirror plane the stencil reads the mirrored node (phi even: p[-1] = p[1]), so the
// slope across the plane is exactly 0 and the mirrored interpolant is C1 through it.
#include "kernels/fields/analytic_fields.h"
#include "kernels/fields/grid_geometry.h"
#include "kernels/fields/trilinear.h"
#include "kernels/physics/hd.h"
#include "kernels/physics/vec3.h"

namespace eglider {

// phi and its derivatives, in the grid's own (mirrored) frame, per unit length.
struct PotentialDerivatives {
  double phi_V;
  double gradient_V_m[3];
  double hessian_V_m2[3][3];
  bool inside;
};

namespace detail {

// The value, d/dt and d2/dt2 weights of one stencil node.
struct SlotWeight {
  double w, dw, d2w;
};

// Catmull-Rom weight of stencil slot s (nodes cell - 1 .. cell + 2) at the fraction t.
EGLIDER_HD SlotWeight catmull_rom(int s, double t) {
  const double t2 = t * t, t3 = t2 * t;
  switch (s) {
    case 0:
      return {0.5 * (-t3 + 2.0 * t2 - t), 0.5 * (-3.0 * t2 + 4.0 * t - 1.0), -3.0 * t + 2.0};
    case 1:
      return {0.5 * (3.0 * t3 - 5.0 * t2 + 2.0), 0.5 * (9.0 * t2 - 10.0 * t), 9.0 * t - 5.0};
    case 2:
      return {0.5 * (-3.0 * t3 + 4.0 * t2 + t), 0.5 * (-9.0 * t2 + 8.0 * t + 1.0), -9.0 * t + 4.0};
    default:
      return {0.5 * (t3 - t2), 0.5 * (3.0 * t2 - 2.0 * t), 3.0 * t - 1.0};
  }
}

EGLIDER_HD void add_scaled(SlotWeight& to, double c, const SlotWeight& from) {
  to.w += c * from.w;
  to.dw += c * from.dw;
  to.d2w += c * from.d2w;
}

// One axis of the stencil around a cell: where it starts, and how the nodes beyond the grid
// fold onto the nodes inside.
struct AxisStencil {
  int cell;          // lower node of the cell, 0 .. nodes - 2
  int last;          // nodes - 1
  double t;          // fraction in the cell
  bool lower_ghost;  // slot 0 is node -1
  bool upper_ghost;  // slot 3 is node `nodes`
  bool mirrored;     // node -1 is the mirror image of node 1
  bool quadratic;    // 3 or more nodes: ghosts are extrapolated quadratically, else linearly
};

EGLIDER_HD AxisStencil axis_stencil(int cell, double t, int nodes, bool mirrored) {
  return {cell, nodes - 1, t, cell == 0, cell + 2 > nodes - 1, mirrored, nodes >= 3};
}

// The node of slot s, clamped into the grid (a ghost slot has weight 0 and reads a real node).
EGLIDER_HD int slot_node(const AxisStencil& a, int s) {
  const int n = a.cell - 1 + s;
  return n < 0 ? 0 : (n > a.last ? a.last : n);
}

// The weight of slot s with the ghosts folded in: p[-1] = p[1] across a mirror plane, else
// p[-1] = 3 p[0] - 3 p[1] + p[2] (2 p[0] - p[1] on a 2-node axis), likewise beyond the far face.
// Computed per slot rather than stored, so the y and z weights of the 64-node sum stay out of
// registers (the GPU kernels run it inside the integrator's state).
EGLIDER_HD SlotWeight folded_weight(const AxisStencil& a, int s) {
  if ((s == 0 && a.lower_ghost) || (s == 3 && a.upper_ghost))
    return {0.0, 0.0, 0.0};
  SlotWeight out = catmull_rom(s, a.t);
  if (a.lower_ghost) {
    const SlotWeight g = catmull_rom(0, a.t);
    const double c = a.mirrored    ? (s == 2 ? 1.0 : 0.0)
                     : a.quadratic ? (s == 1 ? 3.0 : (s == 2 ? -3.0 : 1.0))
                                   : (s == 1 ? 2.0 : (s == 2 ? -1.0 : 0.0));
    add_scaled(out, c, g);
  }
  if (a.upper_ghost) {
    const SlotWeight g = catmull_rom(3, a.t);
    const double c = a.quadratic ? (s == 2 ? 3.0 : (s == 1 ? -3.0 : 1.0))
                                 : (s == 2 ? 2.0 : (s == 1 ? -1.0 : 0.0));
    add_scaled(out, c, g);
  }
  return out;
}

}  // namespace detail

// phi, grad phi and (WithHessian) grad grad phi of the tricubic interpolant at a RIC point, over
// any fetch returning phi at node (i, j, k). Derivatives are in the frame of the stored
// half-space: the caller flips the components that a mirror flips. Outside the stored domain:
// inside = false. Without the Hessian (the propagators' right-hand side) 4 of the 10 sums remain.
template <bool WithHessian, class PotentialFetch>
EGLIDER_HD PotentialDerivatives tricubic_derivatives(const GridGeometry& g,
                                                     const PotentialFetch& phi_at,
                                                     Vec3 r_mirrored_m) {
  const GridCell cell = locate_cell(g, r_mirrored_m);
  PotentialDerivatives out{};
  if (!cell.inside)
    return out;
  const detail::AxisStencil ax = detail::axis_stencil(cell.i, cell.fx, g.nodes[0], false);
  const detail::AxisStencil ay =
      detail::axis_stencil(cell.j, cell.fy, g.nodes[1], mirrors_y(g.symmetry));
  const detail::AxisStencil az =
      detail::axis_stencil(cell.k, cell.fz, g.nodes[2], mirrors_z(g.symmetry));
  detail::SlotWeight wx[4];
  for (int a = 0; a < 4; ++a)
    wx[a] = detail::folded_weight(ax, a);
  // Sums over the stencil of phi times the products of the axes' weights: value (v), first
  // derivatives (x, y, z) and second derivatives (xx ... yz), in units of the cell.
  double v = 0, x = 0, y = 0, z = 0, xx = 0, yy = 0, zz = 0, xy = 0, xz = 0, yz = 0;
  for (int c = 0; c < 4; ++c) {
    const detail::SlotWeight wz = detail::folded_weight(az, c);
    const int k = detail::slot_node(az, c);
    for (int b = 0; b < 4; ++b) {
      const detail::SlotWeight wy = detail::folded_weight(ay, b);
      const int j = detail::slot_node(ay, b);
      double row = 0, row_x = 0, row_xx = 0;
      for (int a = 0; a < 4; ++a) {
        const double f = phi_at(detail::slot_node(ax, a), j, k);
        row += wx[a].w * f;
        row_x += wx[a].dw * f;
        if constexpr (WithHessian)
          row_xx += wx[a].d2w * f;
      }
      // The y-z products of this row, shared by its 4 nodes along x.
      const double p = wy.w * wz.w;
      v += p * row;
      x += p * row_x;
      y += wy.dw * wz.w * row;
      z += wy.w * wz.dw * row;
      if constexpr (WithHessian) {
        xx += p * row_xx;
        yy += wy.d2w * wz.w * row;
        zz += wy.w * wz.d2w * row;
        xy += wy.dw * wz.w * row_x;
        xz += wy.w * wz.dw * row_x;
        yz += wy.dw * wz.dw * row;
      }
    }
  }
  const double hx = 1.0 / g.spacing_m.x, hy = 1.0 / g.spacing_m.y, hz = 1.0 / g.spacing_m.z;
  out.phi_V = v;
  out.gradient_V_m[0] = x * hx;
  out.gradient_V_m[1] = y * hy;
  out.gradient_V_m[2] = z * hz;
  out.inside = true;
  if constexpr (WithHessian) {
    out.hessian_V_m2[0][0] = xx * hx * hx;
    out.hessian_V_m2[1][1] = yy * hy * hy;
    out.hessian_V_m2[2][2] = zz * hz * hz;
    out.hessian_V_m2[0][1] = out.hessian_V_m2[1][0] = xy * hx * hy;
    out.hessian_V_m2[0][2] = out.hessian_V_m2[2][0] = xz * hx * hz;
    out.hessian_V_m2[1][2] = out.hessian_V_m2[2][1] = yz * hy * hz;
  }
  return out;
}

// E = -grad phi of the tricubic interpolant, mirrored back to r.
template <class PotentialFetch>
EGLIDER_HD FieldSample tricubic_sample(const GridGeometry& g, const PotentialFetch& phi_at,
                                       Vec3 r) {
  const MirroredPoint m = mirror_into_domain(g, r);
  const PotentialDerivatives d = tricubic_derivatives<false>(g, phi_at, m.r_ric_m);
  if (!d.inside)
    return {{0.0, 0.0, 0.0}, 0.0, false};
  return {{-d.gradient_V_m[0], -m.sign_y * d.gradient_V_m[1], -m.sign_z * d.gradient_V_m[2]},
          d.phi_V,
          true};
}

// E = -grad phi and grad E = -grad grad phi of the tricubic interpolant, mirrored back to r.
template <class PotentialFetch>
EGLIDER_HD FieldGradientSample tricubic_with_gradient(const GridGeometry& g,
                                                      const PotentialFetch& phi_at, Vec3 r) {
  const MirroredPoint m = mirror_into_domain(g, r);
  const PotentialDerivatives d = tricubic_derivatives<true>(g, phi_at, m.r_ric_m);
  FieldGradientSample out{};
  if (!d.inside)
    return out;  // zero field, inside_domain = false
  const double s[3] = {1.0, m.sign_y, m.sign_z};
  out.value = {
      {-d.gradient_V_m[0], -s[1] * d.gradient_V_m[1], -s[2] * d.gradient_V_m[2]}, d.phi_V, true};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      out.grad_e_V_m2.m[i][j] = -s[i] * s[j] * d.hessian_V_m2[i][j];
  return out;
}

}  // namespace eglider
