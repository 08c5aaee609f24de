#pragma once
// Import of a field given as CSV points x, y, z, Ex, Ey, Ez, phi (SI units) on a complete regular
// grid, in any row and column order; the rules are documented in docs/field-import.md.
#include <string>

#include "fields/field_data.h"

namespace eglider {

// The grid's node (0, 0, 0) is the point of smallest x, y and z; body centre at the grid origin
// and no symmetry: the caller applies the placement. Throws InputError naming the file and line.
FieldData import_csv_field(const std::string& path);

}  // namespace eglider
