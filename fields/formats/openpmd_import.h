#pragma once
// Import of E and phi meshes from openPMD 1.x HDF5 output (WarpX, PIConGPU, ...): the supported
// subset is documented in docs/field-import.md.
#include <optional>
#include <string>

#include "fields/field_data.h"

namespace eglider {

struct OpenPmdSelection {
  std::optional<long long> iteration;  // unset: the only iteration, or the last one
  std::string e_mesh = "E";            // vector mesh record with components x, y, z (V/m)
  std::string phi_mesh = "phi";        // scalar mesh record (V)
};

// The field on phi's nodes in SI units, body centre at the grid origin and no symmetry: the
// caller applies the placement. Throws InputError naming the file and the offending object.
FieldData import_openpmd_field(const std::string& path, const OpenPmdSelection& selection = {});

// An HDF5 file with the root attribute "openPMD"; false for anything else, and InputError only
// where the HDF5 library fails on the file (host/base/hdf5_probe.h).
bool is_openpmd_file(const std::string& path);

}  // namespace eglider
