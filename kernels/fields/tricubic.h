#pragma once
// Tricubic interpolation of phi with the stored E as its slopes, with its exact gradient and
// Hessian: E = -grad phi and grad E = -grad grad phi hold for the interpolant itself, so U,
// grad U and the Hessian of the analyses are one function and its derivatives
// (docs/interpolation.md). It is the tricubic Hermite interpolant (Lekien and Marsden 2005) of
// each cell's 8 nodes: at every node it takes phi, its three first derivatives (-E, the field
// code's own) and its mixed derivatives d2/dxdy, d2/dxdz, d2/dydz, d3/dxdydz (differences of E,
// made once on the host: fields/tricubic_nodes.h). phi and E are continuous across every face
// (C1) and equal the stored phi and E at the nodes.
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

// The value, d/dt and d2/dt2 weights of one stencil slot.
struct SlotWeight {
  double w, dw, d2w;
};

// Cubic Hermite weight of slot s along one axis at the fraction t of the cell: slot 2 a + d is
// node a (0: the cell's lower node, 1: its upper) and derivative order d (0: the value, 1: the
// derivative in cell units). Computed per slot rather than stored, so the y and z weights of the
// 64-term sum stay out of registers (the GPU kernels run it inside the integrator's state).
EGLIDER_HD SlotWeight hermite_weight(int s, double t) {
  const double t2 = t * t;
  switch (s) {
    case 0:
      return {2.0 * t2 * t - 3.0 * t2 + 1.0, 6.0 * t2 - 6.0 * t, 12.0 * t - 6.0};
    case 1:
      return {t2 * t - 2.0 * t2 + t, 3.0 * t2 - 4.0 * t + 1.0, 6.0 * t - 4.0};
    case 2:
      return {-2.0 * t2 * t + 3.0 * t2, -6.0 * t2 + 6.0 * t, 6.0 - 12.0 * t};
    default:
      return {t2 * t - t2, 3.0 * t2 - 2.0 * t, 6.0 * t - 2.0};
  }
}

}  // namespace detail

// phi, grad phi and (WithHessian) grad grad phi of the interpolant at a RIC point, over any
// fetch returning, for the cell with lower node (i, j, k) and the slots (a, b, c), the node
// derivative that slot product weights. Derivatives are in the frame of the stored half-space:
// the caller flips the components that a mirror flips. Outside the stored domain: inside =
// false. Without the Hessian (the propagators' right-hand side) 4 of the 10 sums remain.
template <bool WithHessian, class CoefficientFetch>
EGLIDER_HD PotentialDerivatives tricubic_derivatives(const GridGeometry& g,
                                                     const CoefficientFetch& coefficient_at,
                                                     Vec3 r_mirrored_m) {
  const GridCell cell = locate_cell(g, r_mirrored_m);
  PotentialDerivatives out{};
  if (!cell.inside)
    return out;
  detail::SlotWeight wx[4];
  for (int a = 0; a < 4; ++a)
    wx[a] = detail::hermite_weight(a, cell.fx);
  // Sums over the slots of the node derivatives times the products of the axes' weights: value
  // (v), first derivatives (x, y, z) and second derivatives (xx ... yz), in units of the cell.
  double v = 0, x = 0, y = 0, z = 0, xx = 0, yy = 0, zz = 0, xy = 0, xz = 0, yz = 0;
  for (int c = 0; c < 4; ++c) {
    const detail::SlotWeight wz = detail::hermite_weight(c, cell.fz);
    for (int b = 0; b < 4; ++b) {
      const detail::SlotWeight wy = detail::hermite_weight(b, cell.fy);
      double row = 0, row_x = 0, row_xx = 0;
      for (int a = 0; a < 4; ++a) {
        const double f = coefficient_at(cell.i, cell.j, cell.k, a, b, c);
        row += wx[a].w * f;
        row_x += wx[a].dw * f;
        if constexpr (WithHessian)
          row_xx += wx[a].d2w * f;
      }
      // The y-z products of this row, shared by its 4 slots along x.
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

// E = -grad phi of the interpolant, mirrored back to r.
template <class CoefficientFetch>
EGLIDER_HD FieldSample tricubic_sample(const GridGeometry& g,
                                       const CoefficientFetch& coefficient_at, Vec3 r) {
  const MirroredPoint m = mirror_into_domain(g, r);
  const PotentialDerivatives d = tricubic_derivatives<false>(g, coefficient_at, m.r_ric_m);
  if (!d.inside)
    return {{0.0, 0.0, 0.0}, 0.0, false};
  return {{-d.gradient_V_m[0], -m.sign_y * d.gradient_V_m[1], -m.sign_z * d.gradient_V_m[2]},
          d.phi_V,
          true};
}

// E = -grad phi and grad E = -grad grad phi of the interpolant, mirrored back to r.
template <class CoefficientFetch>
EGLIDER_HD FieldGradientSample tricubic_with_gradient(const GridGeometry& g,
                                                      const CoefficientFetch& coefficient_at,
                                                      Vec3 r) {
  const MirroredPoint m = mirror_into_domain(g, r);
  const PotentialDerivatives d = tricubic_derivatives<true>(g, coefficient_at, m.r_ric_m);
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
