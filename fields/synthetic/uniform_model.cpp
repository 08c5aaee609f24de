#include "fields/synthetic/uniform_model.h"

#include "fields/synthetic/model_parameters.h"

namespace eglider {

UniformModel::UniformModel(const nlohmann::json& parameters) {
  ModelParameters p("uniform", parameters, {"e_field_V_m"});
  e_field_V_m_ = p.vector3("e_field_V_m", {0.0, 0.0, 0.0});
  resolved_ = p.resolved();
}

FieldPointValue UniformModel::evaluate(Vec3 r_ric_m) const {
  return {e_field_V_m_, -dot(e_field_V_m_, r_ric_m)};
}

}  // namespace eglider
