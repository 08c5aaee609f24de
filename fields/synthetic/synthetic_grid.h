#pragma once
// Sampling a synthetic model onto a field grid.
#include "fields/field_data.h"
#include "fields/synthetic/synthetic_model.h"

namespace eglider {

// The study's PIC grid: 120 x 30 x 30 cells of 1.4 m (121 x 31 x 31 nodes), grid origin (0, 0, 0),
// body centre at grid (56, 0, 0), quarter domain y >= 0, z >= 0 (kQuarterYZ).
GridGeometry study_grid();

// Node values = model.evaluate at each node (inside a body that is E = 0 and the surface phi
// along the node's direction, see synthetic_model.h). Metadata: source "synthetic:<name>",
// synthetic = true, the resolved model parameters and plasma parameters. Throws InputError when
// the grid mirrors an axis about which the model is not symmetric, and validates the result.
FieldData generate_synthetic_field(const SyntheticModel& model, const GridGeometry& grid);

}  // namespace eglider
