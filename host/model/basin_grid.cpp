#include "host/model/basin_grid.h"

#include "kernels/dispersion/draw_sample.h"

namespace eglider {
namespace {

double component(Vec3 v, int axis) {
  return axis == 0 ? v.x : (axis == 1 ? v.y : v.z);
}

}  // namespace

BasinGrid make_basin_grid(const BasinSection& basin) {
  BasinGrid grid{};
  switch (basin.plane) {
    case BasinPlane::kXy:
      grid.axis[0] = 0, grid.axis[1] = 1;
      break;
    case BasinPlane::kXz:
      grid.axis[0] = 0, grid.axis[1] = 2;
      break;
    case BasinPlane::kYz:
      grid.axis[0] = 1, grid.axis[1] = 2;
      break;
  }
  grid.center_m = {basin.center_m[0], basin.center_m[1], basin.center_m[2]};
  grid.columns = basin.resolution[0];
  grid.rows = basin.resolution[1];
  const int pixels[2] = {grid.columns, grid.rows};
  for (int a = 0; a < 2; ++a) {
    grid.step_m[a] = 2.0 * basin.half_width_m[a] / pixels[a];
    grid.first_m[a] =
        component(grid.center_m, grid.axis[a]) - basin.half_width_m[a] + 0.5 * grid.step_m[a];
  }
  return grid;
}

DispersionEntry basin_position_entry(const BasinGrid& grid) {
  DispersionEntry entry{};
  entry.target = DispersionTargetId::kInitialPosition;
  entry.kind = DistributionKind::kPlaneGrid;
  entry.dimension = 3;
  entry.grid_columns = grid.columns;
  const double center[3] = {grid.center_m.x, grid.center_m.y, grid.center_m.z};
  for (int c = 0; c < 3; ++c)
    entry.low[c] = center[c];
  for (int a = 0; a < 2; ++a) {
    entry.low[grid.axis[a]] = grid.first_m[a];
    entry.grid_step[a][grid.axis[a]] = grid.step_m[a];
  }
  return entry;
}

Vec3 basin_pixel_position(const BasinGrid& grid, long long index) {
  // The engine's own draw, so the map's coordinates are the propagated ones bit for bit.
  const DispersionEntry entry = basin_position_entry(grid);
  double r[3];
  draw_plane_grid(entry, index, r);
  return {r[0], r[1], r[2]};
}

const char* basin_axis_name(int axis) {
  return axis == 0 ? "x" : (axis == 1 ? "y" : "z");
}

}  // namespace eglider
