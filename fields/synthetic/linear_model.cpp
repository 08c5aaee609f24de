#include "fields/synthetic/linear_model.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "fields/synthetic/model_parameters.h"

namespace eglider {

LinearModel::LinearModel(const nlohmann::json& parameters) {
  ModelParameters p("linear", parameters, {"e0_V_m", "gradient_V_m2"});
  e0_V_m_ = p.vector3("e0_V_m", {0.0, 0.0, 0.0});
  gradient_V_m2_ = p.matrix3("gradient_V_m2", Mat3{{{0, 0, 0}, {0, 0, 0}, {0, 0, 0}}});
  const auto& g = gradient_V_m2_.m;
  double largest = 0.0;
  for (const auto& row : g)
    for (double v : row)
      largest = std::max(largest, std::fabs(v));
  for (int i = 0; i < 3; ++i)
    for (int j = i + 1; j < 3; ++j) {
      // A non-symmetric G has no potential: E = -grad phi would not hold.
      if (std::fabs(g[i][j] - g[j][i]) > 1e-12 * largest) {
        p.fail("gradient_V_m2",
               fmt::format("must be symmetric for a curl-free field (entry [{}][{}] = {} but "
                           "[{}][{}] = {})",
                           i, j, g[i][j], j, i, g[j][i]));
      }
    }
  // Within rounding of symmetric: use the symmetric part so that E = -grad phi holds exactly.
  for (int i = 0; i < 3; ++i)
    for (int j = i + 1; j < 3; ++j)
      gradient_V_m2_.m[i][j] = gradient_V_m2_.m[j][i] = 0.5 * (g[i][j] + g[j][i]);
  resolved_ = p.resolved();
}

FieldPointValue LinearModel::evaluate(Vec3 r_ric_m) const {
  const Vec3 gr = gradient_V_m2_ * r_ric_m;
  return {e0_V_m_ + gr, -(dot(e0_V_m_, r_ric_m) + 0.5 * dot(r_ric_m, gr))};
}

}  // namespace eglider
