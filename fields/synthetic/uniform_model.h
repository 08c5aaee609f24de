#pragma once
// "uniform": E constant, phi = -E . r (zero at the body centre). Fills all space; the body is
// ignored. For tests and what-if studies.
#include "fields/synthetic/synthetic_model.h"

namespace eglider {

class UniformModel : public SyntheticModel {
 public:
  explicit UniformModel(const nlohmann::json& parameters);
  FieldPointValue evaluate(Vec3 r_ric_m) const override;
  nlohmann::ordered_json resolved_parameters() const override { return resolved_; }
  nlohmann::ordered_json plasma_parameters() const override {
    return nlohmann::ordered_json::object();
  }
  std::string name() const override { return "uniform"; }

 private:
  Vec3 e_field_V_m_{};
  nlohmann::ordered_json resolved_;
};

}  // namespace eglider
