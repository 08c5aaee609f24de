#pragma once
// "pic-like": a smooth analytic field with the features the study reports from PIC: +9 V at the
// sub-solar and -43 V at the anti-solar surface point, a sunlit sheath with a potential minimum
// 2 m up the sub-solar axis, Debye relaxation to 0 V, and a downstream wake. It is the sum of
//   a screened sphere (lambda_sw) whose surface profile runs from V_d (sunlit) to the shadowed
//     potential through a tanh terminator,
//   the sunlit photoelectron layer w(mu) F(h) (sunlit_sheath.h), and
//   the wake (plasma_wake.h),
// with V_d and F's two amplitudes solved so that the sub-solar profile has the requested surface
// value and minimum. Equations and parameters: docs/synthetic-fields.md.
#include "fields/synthetic/plasma_wake.h"
#include "fields/synthetic/screened_sphere.h"
#include "fields/synthetic/sunlit_sheath.h"
#include "fields/synthetic/synthetic_model.h"

namespace eglider {

class PicLikeModel : public SyntheticModel {
 public:
  PicLikeModel(const nlohmann::json& parameters, double body_radius_m);
  FieldPointValue evaluate(Vec3 r_ric_m) const override;
  nlohmann::ordered_json resolved_parameters() const override { return resolved_; }
  nlohmann::ordered_json plasma_parameters() const override { return plasma_; }
  std::string name() const override { return "pic-like"; }

  // The solved quantities: V_d, the sunlit level the screened part sees above the sheath, and
  // F's amplitudes.
  double screened_dayside_potential_V() const { return dayside_V_; }
  const SheathProfile& sheath_profile() const { return sheath_.profile(); }

 private:
  struct Parts;
  static Parts build(const nlohmann::json& parameters, double body_radius_m);
  explicit PicLikeModel(Parts parts);
  FieldPointValue outside(Vec3 r_ric_m) const;

  nlohmann::ordered_json resolved_;
  nlohmann::ordered_json plasma_;
  double dayside_V_;
  ScreenedSphere global_;
  SunlitSheath sheath_;
  PlasmaWake wake_;
};

}  // namespace eglider
