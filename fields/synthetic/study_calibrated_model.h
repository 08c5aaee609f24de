#pragma once
// "study-calibrated": a smooth analytic field fitted so that the study's deterministic analyses
// (Bechini et al., JSR 2021, Sec. IV) come out as the study reports them for its reference
// spacecraft and body. It is pic-like's anchors (+9 V sub-solar and -43 V anti-solar surface
// values, a sheath minimum 2 m up the sub-solar axis, a downstream wake) plus three shape terms
// the study's hover results call for:
//   an extended, nearly uniform radial field out to about 70 m (extended_field.h),
//   a thin sunlit double layer near 42 m from the centre (sunlit_double_layer.h), and
//   an ion-focusing hump on the downstream axis (ion_focus.h),
// with the screened part's sunlit and shadowed levels and the sheath amplitudes solved so that
// the surface values and the minimum are exact, and the hump's centre solved so that E_x on the
// dark axis changes sign at the requested x. A shape fit, not a plasma solution. Equations,
// parameters and what each was fitted to: docs/synthetic-fields.md; the comparison with the
// study: docs/validation.md.
#include "fields/synthetic/extended_field.h"
#include "fields/synthetic/ion_focus.h"
#include "fields/synthetic/plasma_wake.h"
#include "fields/synthetic/screened_sphere.h"
#include "fields/synthetic/sunlit_double_layer.h"
#include "fields/synthetic/sunlit_sheath.h"
#include "fields/synthetic/synthetic_model.h"

namespace eglider {

class StudyCalibratedModel : public SyntheticModel {
 public:
  StudyCalibratedModel(const nlohmann::json& parameters, double body_radius_m);
  FieldPointValue evaluate(Vec3 r_ric_m) const override;
  nlohmann::ordered_json resolved_parameters() const override { return resolved_; }
  nlohmann::ordered_json plasma_parameters() const override { return plasma_; }
  std::string name() const override { return "study-calibrated"; }

  // The solved quantities: the screened part's sunlit and shadowed levels, the sheath
  // amplitudes and the centre of the ion-focusing hump.
  double screened_dayside_potential_V() const { return dayside_V_; }
  double screened_nightside_potential_V() const { return nightside_V_; }
  double ion_focus_center_x_m() const { return focus_center_x_m_; }
  const SheathProfile& sheath_profile() const { return sheath_.profile(); }

 private:
  struct Parts;
  static Parts build(const nlohmann::json& parameters, double body_radius_m);
  explicit StudyCalibratedModel(Parts parts);
  FieldPointValue outside(Vec3 r_ric_m) const;

  nlohmann::ordered_json resolved_;
  nlohmann::ordered_json plasma_;
  double dayside_V_;
  double nightside_V_;
  double focus_center_x_m_;
  ScreenedSphere global_;
  SunlitSheath sheath_;
  SunlitDoubleLayer layer_;
  ExtendedField extended_;
  PlasmaWake wake_;
  IonFocus focus_;
};

}  // namespace eglider
