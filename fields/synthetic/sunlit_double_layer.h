#pragma once
// A thin sunlit shell across which the potential steps down by Delta (a double layer):
//   phi = w(mu) B(h),  B(h) = (Delta/2) (1 - tanh((h - h_s)/d)),  dB/dh = -(Delta/2d) sech^2(...)
// with w the photoemission weight (illuminated_term.h): Delta below the shell, 0 above it, the
// step spread over a thickness of a few d. On the sunlit axis it lowers the outward field by
// up to Delta/(2d) around the shell. The study-calibrated model uses it for the narrow band of
// stable sunlit hovering the study reports near 42 m (docs/synthetic-fields.md).
#include "fields/synthetic/illuminated_term.h"

namespace eglider {

struct DoubleLayerShape {
  double step_V;       // Delta >= 0
  double height_m;     // h_s, altitude of the shell's centre
  double thickness_m;  // d > 0
};

class SunlitDoubleLayer {
 public:
  SunlitDoubleLayer(const DoubleLayerShape& shape, double body_radius_m, double blend_mu)
      : shape_(shape), radius_(body_radius_m), blend_(blend_mu) {}
  RadialValue at(double height_m) const;         // B and dB/dh
  FieldPointValue evaluate(Vec3 r_ric_m) const;  // |r| > 0

 private:
  DoubleLayerShape shape_;
  double radius_;
  double blend_;
};

}  // namespace eglider
