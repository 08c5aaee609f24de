#pragma once
// A gridded field sampled through the tricubic Hermite interpolant of its phi and E
// (kernels/fields/tricubic.h): E, phi and grad E from one function. It reads 8 derivatives of
// phi per node (kTricubicNodeValues; fields/tricubic_nodes.h makes them), in units of the cell,
// node-major with x fastest.
// The field type is a compile-time choice, like GridField: the propagators and the analyses are
// templated on it, so choosing it costs the trilinear path nothing.
#include "kernels/fields/grid_field.h"
#include "kernels/fields/grid_geometry.h"
#include "kernels/fields/tricubic.h"
#include "kernels/physics/hd.h"

namespace eglider {

// Per node: phi, then d/dx, d/dy, d2/dxdy, d/dz, d2/dxdz, d2/dydz, d3/dxdydz of phi (index
// dx + 2 dy + 4 dz), each multiplied by the spacing of every axis it differentiates along.
inline constexpr int kTricubicNodeValues = 8;

EGLIDER_HD long long tricubic_value_count(const GridGeometry& g) {
  return static_cast<long long>(kTricubicNodeValues) * g.nodes[0] * g.nodes[1] * g.nodes[2];
}

struct TricubicNodeFetch {
  const double* values;
  int nx, ny;
  // Slot s of an axis is node offset s / 2 and derivative order s % 2 (detail::hermite_weight).
  EGLIDER_HD double operator()(int i, int j, int k, int a, int b, int c) const {
    const long long node =
        static_cast<long long>(i + (a >> 1)) +
        static_cast<long long>(nx) * (j + (b >> 1) + static_cast<long long>(ny) * (k + (c >> 1)));
    return values[kTricubicNodeValues * node + (a & 1) + 2 * (b & 1) + 4 * (c & 1)];
  }
};

struct TricubicGridField {
  GridGeometry geometry;
  const double* node_values;  // tricubic_value_count values, owned elsewhere (TricubicNodes)
  double scale;               // multiplies E and phi (the field-scale dispersion)

  EGLIDER_HD TricubicNodeFetch fetch() const {
    return {node_values, geometry.nodes[0], geometry.nodes[1]};
  }
  EGLIDER_HD FieldSample sample(Vec3 r) const {
    return scaled_sample(tricubic_sample(geometry, fetch(), r), scale);
  }
  EGLIDER_HD FieldGradientSample sample_with_gradient(Vec3 r) const {
    return scaled_sample(tricubic_with_gradient(geometry, fetch(), r), scale);
  }
  EGLIDER_HD double domain_distance_m(Vec3 r) const {
    return eglider::domain_distance_m(geometry, mirror_into_domain(geometry, r).r_ric_m);
  }
};

EGLIDER_HD TricubicGridField scaled(TricubicGridField field, double factor) {
  field.scale *= factor;
  return field;
}

}  // namespace eglider
