#pragma once
// The near-surface photoelectron layer of the pic-like and study-calibrated models: phi = w(mu)
// F(h), h = |r| - R, F(h) = c1 exp(-h/l) + c2 exp(-2h/l) with l the photoelectron Debye length, and
// w the photoemission weight (illuminated_term.h).
#include "fields/synthetic/illuminated_term.h"

namespace eglider {

struct SheathProfile {
  double c1_V;
  double c2_V;
  double length_m;
  RadialValue at(double height_m) const;  // F(h) and dF/dh
};

class SunlitSheath {
 public:
  SunlitSheath(SheathProfile profile, double body_radius_m, double blend_mu)
      : profile_(profile), radius_(body_radius_m), blend_(blend_mu) {}
  FieldPointValue evaluate(Vec3 r_ric_m) const;  // |r| > 0
  const SheathProfile& profile() const { return profile_; }

 private:
  SheathProfile profile_;
  double radius_;
  double blend_;
};

}  // namespace eglider
