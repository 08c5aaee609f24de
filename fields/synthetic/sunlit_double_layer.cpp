#include "fields/synthetic/sunlit_double_layer.h"

#include <cmath>

namespace eglider {

RadialValue SunlitDoubleLayer::at(double height_m) const {
  const double t = std::tanh((height_m - shape_.height_m) / shape_.thickness_m);
  const double half = 0.5 * shape_.step_V;
  return {half * (1.0 - t), -half * (1.0 - t * t) / shape_.thickness_m};
}

FieldPointValue SunlitDoubleLayer::evaluate(Vec3 r_ric_m) const {
  return illuminated_term(r_ric_m, radius_, blend_, [this](double h) { return at(h); });
}

}  // namespace eglider
