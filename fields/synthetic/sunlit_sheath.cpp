#include "fields/synthetic/sunlit_sheath.h"

#include <cmath>

namespace eglider {

RadialValue SheathProfile::at(double height_m) const {
  const double e1 = std::exp(-height_m / length_m);
  const double e2 = e1 * e1;
  return {c1_V * e1 + c2_V * e2, -(c1_V * e1 + 2.0 * c2_V * e2) / length_m};
}

FieldPointValue SunlitSheath::evaluate(Vec3 r_ric_m) const {
  return illuminated_term(r_ric_m, radius_, blend_, [this](double h) { return profile_.at(h); });
}

}  // namespace eglider
