#pragma once
// The node derivatives of the tricubic-phi interpolant (kernels/fields/tricubic.h), made once on
// the host from a field's phi and E (docs/interpolation.md).
#include <vector>

#include "fields/field_data.h"
#include "kernels/fields/tricubic_grid_field.h"

namespace eglider {

struct TricubicNodes {
  GridGeometry geometry{};
  std::vector<double> values;  // tricubic_value_count(geometry), layout of TricubicNodeFetch

  TricubicGridField view(double scale = 1.0) const { return {geometry, values.data(), scale}; }
};

// phi and -E are the value and first derivatives as stored; the mixed derivatives are central
// differences of -E (second-order one-sided at an outer face, first order on an axis of 2 nodes),
// symmetrised over the components that give them (d2phi/dxdy from dE_x/dy and dE_y/dx, ...).
// On a mirror plane the derivatives odd in its normal are 0: phi is even across it.
TricubicNodes make_tricubic_nodes(const FieldData& field);

}  // namespace eglider
