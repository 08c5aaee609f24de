#include "fields/field_symmetry.h"

#include <optional>

#include "host/base/errors.h"

namespace eglider {

FieldSymmetry parse_symmetry(const std::string& name, const std::string& where) {
  if (const std::optional<FieldSymmetry> symmetry = find_choice(kSymmetryChoices, name))
    return *symmetry;
  throw InputError(where + ": unknown symmetry '" + name +
                   "' (valid: none, mirror-y, mirror-z, quarter-yz)");
}

}  // namespace eglider
