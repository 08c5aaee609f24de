#include "fields/field_data.h"

#include <cmath>

#include <fmt/format.h>

#include "host/base/errors.h"
#include "host/base/memory_limit.h"

namespace eglider {

void check_claimed_node_count(long long nx, long long ny, long long nz,
                              const std::string& source_name) {
  if (nx < 2 || ny < 2 || nz < 2) {
    throw InputError(fmt::format("{}: grid must have at least 2 nodes per axis (got {} x {} x {})",
                                 source_name, nx, ny, nz));
  }
  // Divide instead of multiplying so absurd claims cannot overflow.
  if (nx > kMaxFieldNodes / ny || nx * ny > kMaxFieldNodes / nz) {
    throw InputError(fmt::format(
        "{}: grid of {} x {} x {} nodes exceeds the limit of {} nodes; refusing to allocate",
        source_name, nx, ny, nz, kMaxFieldNodes));
  }
  // Four doubles a node, and one more while a component is read from the file, before any of
  // them is allocated.
  require_memory(fmt::format("{}: a grid of {} x {} x {} nodes", source_name, nx, ny, nz),
                 5.0 * sizeof(double) * static_cast<double>(nx * ny * nz));
}

namespace {

// A NaN placement would put the field nowhere and every sample outside it: a silent zero field.
void require_finite_point(const double (&point)[3], const char* name,
                          const std::string& source_name) {
  if (std::isfinite(point[0]) && std::isfinite(point[1]) && std::isfinite(point[2]))
    return;
  throw InputError(fmt::format("{}: {} must be three finite numbers in m (got [{}, {}, {}])",
                               source_name, name, point[0], point[1], point[2]));
}

}  // namespace

void validate_field_data(const FieldData& field, const std::string& source_name) {
  const GridGeometry& g = field.geometry;
  check_claimed_node_count(g.nodes[0], g.nodes[1], g.nodes[2], source_name);
  const double spacing[3] = {g.spacing_m.x, g.spacing_m.y, g.spacing_m.z};
  for (int a = 0; a < 3; ++a) {
    if (!(std::isfinite(spacing[a]) && spacing[a] > 0.0)) {
      throw InputError(fmt::format("{}: grid spacing along {} must be finite and > 0 m (got {})",
                                   source_name, "xyz"[a], spacing[a]));
    }
  }
  if (static_cast<long long>(field.nodes.size()) != 4 * field.node_count()) {
    throw InputError(fmt::format("{}: {} node values for a {} x {} x {} grid (expected {})",
                                 source_name, field.nodes.size(), g.nodes[0], g.nodes[1],
                                 g.nodes[2], 4 * field.node_count()));
  }
  static const char* kComponents[4] = {"E_x", "E_y", "E_z", "phi"};
  for (std::size_t n = 0; n < field.nodes.size(); ++n) {
    if (!std::isfinite(field.nodes[n])) {
      const long long node = static_cast<long long>(n / 4);
      const long long i = node % g.nodes[0];
      const long long j = (node / g.nodes[0]) % g.nodes[1];
      const long long k = node / (static_cast<long long>(g.nodes[0]) * g.nodes[1]);
      throw InputError(fmt::format("{}: non-finite {} at node ({}, {}, {}) (got {})", source_name,
                                   kComponents[n % 4], i, j, k, field.nodes[n]));
    }
  }
  const double origin[3] = {g.grid_origin_m.x, g.grid_origin_m.y, g.grid_origin_m.z};
  const double center[3] = {g.body_center_grid_m.x, g.body_center_grid_m.y, g.body_center_grid_m.z};
  require_finite_point(origin, "grid origin", source_name);
  require_finite_point(center, "body_center_grid_m", source_name);
  const bool mirrored[3] = {false, mirrors_y(g.symmetry), mirrors_z(g.symmetry)};
  for (int a = 1; a < 3; ++a) {
    if (mirrored[a] && std::fabs(origin[a] - center[a]) > 1e-9 * spacing[a]) {
      throw InputError(fmt::format(
          "{}: mirroring about {} = 0 needs the grid to start on the mirror plane (grid origin "
          "{} m, body centre {} m along {})",
          source_name, "xyz"[a], origin[a], center[a], "xyz"[a]));
    }
  }
}

}  // namespace eglider
