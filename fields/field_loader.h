#pragma once
// One entry point for field files, whatever wrote them: eglider's native HDF5, openPMD (HDF5) from
// PIC codes, or a CSV point table; and the full-domain grid for synthetic models.
#include <array>
#include <optional>
#include <string>

#include "fields/field_data.h"

namespace eglider {

// Placement the user supplies for files that do not carry it (openPMD, CSV) or to override it.
struct FieldPlacement {
  std::string symmetry;  // empty: keep the file's (none for imports)
  std::optional<std::array<double, 3>> body_center_grid_m;
};

FieldData load_field_file(const std::string& path, const FieldPlacement& placement = {});

// A full (unmirrored) grid covering RIC [x0, x1] x [y0, y1] x [z0, z1] at `spacing_m`, the body
// centre at the RIC origin; the extent is rounded up to whole cells.
GridGeometry full_domain_grid(const std::array<double, 6>& extent_ric_m, double spacing_m);

}  // namespace eglider
