#pragma once
// A gridded field over FP64 node values in memory (the CPU path, and the GPU's plain
// global-memory path). Nodes are {E_x, E_y, E_z, phi}, x fastest: index i + nx (j + ny k).
#include "kernels/fields/grid_geometry.h"
#include "kernels/fields/trilinear.h"
#include "kernels/physics/hd.h"

namespace eglider {

struct GridNodeFetch {
  const double* nodes;
  int nx, ny;
  EGLIDER_HD NodeValue operator()(int i, int j, int k) const {
    const double* n =
        nodes + 4 * (static_cast<long long>(i) +
                     static_cast<long long>(nx) * (j + static_cast<long long>(ny) * k));
    return {n[0], n[1], n[2], n[3]};
  }
};

struct GridField {
  GridGeometry geometry;
  const double* nodes;  // 4 * nx * ny * nz values, owned elsewhere (FieldData)
  double scale;         // multiplies E and phi (the field-scale dispersion)

  EGLIDER_HD GridNodeFetch fetch() const { return {nodes, geometry.nodes[0], geometry.nodes[1]}; }
  EGLIDER_HD FieldSample sample(Vec3 r) const {
    return scaled_sample(trilinear_sample(geometry, fetch(), r), scale);
  }
  EGLIDER_HD FieldGradientSample sample_with_gradient(Vec3 r) const {
    return scaled_sample(trilinear_with_gradient(geometry, fetch(), r), scale);
  }
  EGLIDER_HD double domain_distance_m(Vec3 r) const {
    return eglider::domain_distance_m(geometry, mirror_into_domain(geometry, r).r_ric_m);
  }
};

EGLIDER_HD GridField scaled(GridField field, double factor) {
  field.scale *= factor;
  return field;
}

}  // namespace eglider
