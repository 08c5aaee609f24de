#pragma once
// The pixel grid of a basin campaign ([basin] of the campaign file): which RIC axes span the
// plane, where each pixel centre lies, and the plan entry that hands sample i pixel i.
#include "host/model/campaign_settings.h"
#include "kernels/dispersion/dispersion_plan.h"
#include "kernels/physics/vec3.h"

namespace eglider {

struct BasinGrid {
  int axis[2];        // RIC axes of the plane's first and second directions (0 x, 1 y, 2 z)
  double first_m[2];  // centre of pixel (0, 0) along each axis
  double step_m[2];   // pixel size along each axis
  int columns, rows;  // pixels along the first and second axes
  Vec3 center_m;      // the map centre (its normal coordinate is the plane's offset)
};

BasinGrid make_basin_grid(const BasinSection& basin);
// Pixel centre of sample `index` (row-major, first axis fastest), as the engine draws it.
Vec3 basin_pixel_position(const BasinGrid& grid, long long index);
// The initial.position entry of the campaign's plan: kind plane_grid, no random numbers.
DispersionEntry basin_position_entry(const BasinGrid& grid);
const char* basin_axis_name(int axis);

}  // namespace eglider
