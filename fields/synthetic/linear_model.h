#pragma once
// "linear": E = e0 + G r and phi = -(e0 . r + r . G r / 2), zero at the body centre. G must be
// symmetric (curl-free); its trace is the space-charge term -lap(phi) and may be anything. Fills
// all space; the body is ignored. For tests and what-if studies.
#include "fields/synthetic/synthetic_model.h"

namespace eglider {

class LinearModel : public SyntheticModel {
 public:
  explicit LinearModel(const nlohmann::json& parameters);
  FieldPointValue evaluate(Vec3 r_ric_m) const override;
  nlohmann::ordered_json resolved_parameters() const override { return resolved_; }
  nlohmann::ordered_json plasma_parameters() const override {
    return nlohmann::ordered_json::object();
  }
  std::string name() const override { return "linear"; }

 private:
  Vec3 e0_V_m_{};
  Mat3 gradient_V_m2_{};
  nlohmann::ordered_json resolved_;
};

}  // namespace eglider
