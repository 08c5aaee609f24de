#include "fields/synthetic/ion_focus.h"

#include <cmath>

namespace eglider {

FieldPointValue IonFocus::evaluate(Vec3 r_ric_m) const {
  const double dx = r_ric_m.x - shape_.center_x_m;
  const double sx2 = shape_.length_m * shape_.length_m;
  const double sr2 = shape_.radius_m * shape_.radius_m;
  const double rho2 = r_ric_m.y * r_ric_m.y + r_ric_m.z * r_ric_m.z;
  const double phi = shape_.potential_V * std::exp(-0.5 * (dx * dx / sx2 + rho2 / sr2));
  // E = -grad phi = phi (dx/s_x^2, y/s_rho^2, z/s_rho^2).
  return {{phi * dx / sx2, phi * r_ric_m.y / sr2, phi * r_ric_m.z / sr2}, phi};
}

}  // namespace eglider
