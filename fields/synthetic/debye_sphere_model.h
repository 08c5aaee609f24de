#pragma once
// "debye-sphere": the screened (Debye-Hueckel) potential outside the body for a surface
// potential that depends on the angle from the sub-solar point (physics_refs.md section 2).
// Parameters and defaults: docs/synthetic-fields.md.
#include "fields/synthetic/screened_sphere.h"
#include "fields/synthetic/synthetic_model.h"

namespace eglider {

class DebyeSphereModel : public SyntheticModel {
 public:
  DebyeSphereModel(const nlohmann::json& parameters, double body_radius_m);
  FieldPointValue evaluate(Vec3 r_ric_m) const override;
  nlohmann::ordered_json resolved_parameters() const override { return resolved_; }
  nlohmann::ordered_json plasma_parameters() const override;
  std::string name() const override { return "debye-sphere"; }

  // a_l of the surface profile, l = 0 .. l_max (V).
  const std::vector<double>& coefficients() const { return sphere_.coefficients(); }

 private:
  static ScreenedSphere build(const nlohmann::json& parameters, double body_radius_m,
                              nlohmann::ordered_json& resolved);

  nlohmann::ordered_json resolved_;
  ScreenedSphere sphere_;
};

// Refuses body radii that are not finite and > 0 (every model with a body needs one).
void check_body_radius(const std::string& model, double body_radius_m);

}  // namespace eglider
