#pragma once
// A gridded field sampled through the tricubic interpolant of its phi nodes alone
// (kernels/fields/tricubic.h): E, phi and grad E from one function. Same node layout and
// ownership as GridField ({E_x, E_y, E_z, phi} per node, x fastest); the stored E is not read.
// The field type is a compile-time choice, like GridField: the propagators and the analyses are
// templated on it, so choosing it costs the trilinear path nothing.
#include "kernels/fields/grid_field.h"
#include "kernels/fields/grid_geometry.h"
#include "kernels/fields/tricubic.h"
#include "kernels/physics/hd.h"

namespace eglider {

struct GridPotentialFetch {
  const double* nodes;
  int nx, ny;
  EGLIDER_HD double operator()(int i, int j, int k) const {
    return nodes[4 * (static_cast<long long>(i) +
                      static_cast<long long>(nx) * (j + static_cast<long long>(ny) * k)) +
                 3];
  }
};

struct TricubicGridField {
  GridGeometry geometry;
  const double* nodes;  // 4 * nx * ny * nz values, owned elsewhere (FieldData)
  double scale;         // multiplies E and phi (the field-scale dispersion)

  EGLIDER_HD GridPotentialFetch fetch() const {
    return {nodes, geometry.nodes[0], geometry.nodes[1]};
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

EGLIDER_HD TricubicGridField tricubic_view(const GridField& field) {
  return {field.geometry, field.nodes, field.scale};
}

}  // namespace eglider
