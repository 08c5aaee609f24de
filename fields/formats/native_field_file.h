#pragma once
// eglider's own field file (HDF5, documented in docs/field-format.md): E and phi as [nz, ny, nx]
// datasets with x_m, y_m, z_m dimension scales, units attributes, placement, symmetry and
// provenance, readable with h5py or xarray.
#include <string>

#include "fields/field_data.h"
#include "fields/field_symmetry.h"

namespace eglider {

constexpr const char* kNativeFieldFormat = "eglider-field";
constexpr int kNativeFieldFormatVersion = 1;

bool is_native_field_file(const std::string& path);
FieldData read_native_field(const std::string& path);
// Writes through a temporary file renamed into place: a failure leaves no partial file.
void write_native_field(const FieldData& field, const std::string& path);

}  // namespace eglider
