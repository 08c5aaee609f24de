#pragma once
// Export of a field to VTK XML ImageData (.vti) for ParaView: E and phi on the stored nodes in
// RIC coordinates, with provenance, the synthetic flag and the symmetry kept in the file.
#include <string>

#include "fields/field_data.h"

namespace eglider {

// ASCII data arrays (exact FP64 round trip); only the stored domain is written, mirror images
// are not. Writes through a temporary file renamed into place: a failure leaves no partial file.
void export_vti(const FieldData& field, const std::string& path);

}  // namespace eglider
