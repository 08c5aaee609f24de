#pragma once
// The /basin group that a basin campaign adds to its results file (docs/results-format.md):
// the class image, hold times, captures and the equilibria they refer to.
#include <hdf5.h>

#include "analysis/basin_map.h"

namespace eglider {

// Group /basin: class [rows][columns] (uint8, names attribute), hold_time_s, captured_by,
// axis0_m / axis1_m pixel centres, equilibria; attributes plane, axes, capture_radius_m ...
void write_basin_group(hid_t file, const BasinMap& map);

}  // namespace eglider
