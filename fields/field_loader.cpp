#include "fields/field_loader.h"

#include <cmath>
#include <fstream>

#include <fmt/format.h>

#include "fields/formats/csv_import.h"
#include "fields/formats/native_field_file.h"
#include "fields/formats/openpmd_import.h"
#include "host/base/errors.h"
#include "host/base/hdf5.h"
#include "host/base/hdf5_probe.h"

namespace eglider {
namespace {

bool has_csv_extension(const std::string& path) {
  return path.size() >= 4 && path.compare(path.size() - 4, 4, ".csv") == 0;
}

FieldData read_hdf5_field(const std::string& path) {
  if (is_native_field_file(path))
    return read_native_field(path);
  if (is_openpmd_file(path))
    return import_openpmd_field(path);
  throw InputError(path +
                   ": HDF5 file is neither an eglider field file (root attribute "
                   "format = \"eglider-field\") nor openPMD (root attribute openPMD)");
}

}  // namespace

FieldData load_field_file(const std::string& path, const FieldPlacement& placement) {
  if (!std::ifstream(path).good())
    throw InputError("cannot open field file '" + path + "'");
  FieldData field;
  if (h5::is_hdf5_file(path)) {
    // Telling the formats apart reads the file too: all of it is probed at once.
    read_hdf5_input(path, [&] { field = read_hdf5_field(path); });
  } else if (has_csv_extension(path)) {
    field = import_csv_field(path);
  } else {
    throw InputError(path +
                     ": unrecognised field file (valid: eglider or openPMD HDF5, or CSV "
                     "with columns x, y, z, Ex, Ey, Ez, phi)");
  }
  if (!placement.symmetry.empty()) {
    field.geometry.symmetry = parse_symmetry(placement.symmetry, path + ": symmetry");
  }
  if (placement.body_center_grid_m) {
    const auto& c = *placement.body_center_grid_m;
    field.geometry.body_center_grid_m = {c[0], c[1], c[2]};
  }
  validate_field_data(field, path);
  return field;
}

GridGeometry full_domain_grid(const std::array<double, 6>& extent_ric_m, double spacing_m) {
  GridGeometry g{};
  for (int a = 0; a < 3; ++a) {
    const double length = extent_ric_m[2 * a + 1] - extent_ric_m[2 * a];
    const double cells = std::ceil(length / spacing_m - 1e-9);
    g.nodes[a] = static_cast<int>(std::fmin(cells + 1.0, 2e9));
  }
  check_claimed_node_count(g.nodes[0], g.nodes[1], g.nodes[2], "field.grid_extent");
  g.spacing_m = {spacing_m, spacing_m, spacing_m};
  g.grid_origin_m = {0.0, 0.0, 0.0};
  g.body_center_grid_m = {-extent_ric_m[0], -extent_ric_m[2], -extent_ric_m[4]};
  g.symmetry = FieldSymmetry::kNone;
  return g;
}

}  // namespace eglider
