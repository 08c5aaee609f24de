#include "fields/synthetic/synthetic_grid.h"

#include <cmath>

#include <fmt/format.h>

#include "host/base/errors.h"

namespace eglider {
namespace {

Vec3 node_position(const GridGeometry& g, int i, int j, int k) {
  const Vec3 grid = g.grid_origin_m + Vec3{i * g.spacing_m.x, j * g.spacing_m.y, k * g.spacing_m.z};
  return grid - g.body_center_grid_m;
}

bool nearly_equal(double a, double b) {
  return std::fabs(a - b) <= 1e-9 * std::fmax(std::fabs(a), std::fabs(b)) + 1e-12;
}

// A mirrored grid stores half the space; a model that is not even in y (or z) would be silently
// replaced by its mirror image on the other half. Probe nodes spread over the grid, off the
// mirror plane (the grid starts on it).
void check_mirror_symmetry(const SyntheticModel& model, const GridGeometry& g, char axis) {
  constexpr int kProbes = 7;
  const int first_j = axis == 'y' ? 1 : 0, first_k = axis == 'z' ? 1 : 0;
  for (int a = 0; a < kProbes; ++a)
    for (int b = first_j; b < kProbes; ++b)
      for (int c = first_k; c < kProbes; ++c) {
        const Vec3 r = node_position(g, a * (g.nodes[0] - 1) / (kProbes - 1),
                                     b * (g.nodes[1] - 1) / (kProbes - 1),
                                     c * (g.nodes[2] - 1) / (kProbes - 1));
        const Vec3 mirrored = axis == 'y' ? Vec3{r.x, -r.y, r.z} : Vec3{r.x, r.y, -r.z};
        const FieldPointValue v = model.evaluate(r), m = model.evaluate(mirrored);
        const double sy = axis == 'y' ? -1.0 : 1.0, sz = axis == 'z' ? -1.0 : 1.0;
        if (!(nearly_equal(v.potential_V, m.potential_V) &&
              nearly_equal(v.e_field_V_m.x, m.e_field_V_m.x) &&
              nearly_equal(v.e_field_V_m.y, sy * m.e_field_V_m.y) &&
              nearly_equal(v.e_field_V_m.z, sz * m.e_field_V_m.z))) {
          throw InputError(fmt::format(
              "synthetic:{}: the grid mirrors about {} = 0 but the model is not symmetric about "
              "it (at RIC ({}, {}, {}) m: phi = {} V, E = ({}, {}, {}) V/m; mirrored: phi = {} V, "
              "E = ({}, {}, {}) V/m); use a grid without that symmetry",
              model.name(), axis, r.x, r.y, r.z, v.potential_V, v.e_field_V_m.x, v.e_field_V_m.y,
              v.e_field_V_m.z, m.potential_V, m.e_field_V_m.x, m.e_field_V_m.y, m.e_field_V_m.z));
        }
      }
}

}  // namespace

GridGeometry study_grid() {
  GridGeometry g{};
  g.nodes[0] = 121;
  g.nodes[1] = 31;
  g.nodes[2] = 31;
  g.spacing_m = {1.4, 1.4, 1.4};
  g.grid_origin_m = {0.0, 0.0, 0.0};
  g.body_center_grid_m = {56.0, 0.0, 0.0};
  g.symmetry = FieldSymmetry::kQuarterYZ;
  return g;
}

FieldData generate_synthetic_field(const SyntheticModel& model, const GridGeometry& grid) {
  const std::string source = "synthetic:" + model.name();
  check_claimed_node_count(grid.nodes[0], grid.nodes[1], grid.nodes[2], source);
  if (mirrors_y(grid.symmetry))
    check_mirror_symmetry(model, grid, 'y');
  if (mirrors_z(grid.symmetry))
    check_mirror_symmetry(model, grid, 'z');

  FieldData field;
  field.geometry = grid;
  field.nodes.resize(4 * static_cast<std::size_t>(field.node_count()));
  const int nx = grid.nodes[0], ny = grid.nodes[1], nz = grid.nodes[2];
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const FieldPointValue v = model.evaluate(node_position(grid, i, j, k));
        double* n = &field.nodes[4 * (i + static_cast<std::size_t>(nx) *
                                              (j + static_cast<std::size_t>(ny) * k))];
        n[0] = v.e_field_V_m.x;
        n[1] = v.e_field_V_m.y;
        n[2] = v.e_field_V_m.z;
        n[3] = v.potential_V;
      }
  field.metadata.source = source;
  field.metadata.synthetic = true;
  field.metadata.model_parameters = model.resolved_parameters();
  field.metadata.plasma_parameters = model.plasma_parameters();
  field.metadata.provenance = "eglider synthetic model " + model.name() + "; not PIC data";
  validate_field_data(field, source);
  return field;
}

}  // namespace eglider
