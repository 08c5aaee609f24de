#pragma once
// The spellings of a field grid's mirror symmetry, shared by the field file, the campaign key
// field.symmetry and `eglider field convert --symmetry`.
#include <string>

#include "host/base/choice_table.h"
#include "kernels/fields/grid_geometry.h"

namespace eglider {

inline constexpr ChoiceTable<FieldSymmetry, 4> kSymmetryChoices{
    {{"none", FieldSymmetry::kNone},
     {"mirror-y", FieldSymmetry::kMirrorY},
     {"mirror-z", FieldSymmetry::kMirrorZ},
     {"quarter-yz", FieldSymmetry::kQuarterYZ}}};

inline const char* symmetry_name(FieldSymmetry symmetry) {
  return choice_name(kSymmetryChoices, symmetry).data();
}

// Throws InputError naming `where` and the valid names.
FieldSymmetry parse_symmetry(const std::string& name, const std::string& where);

}  // namespace eglider
