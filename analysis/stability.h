#pragma once
// Linear stability of an equilibrium of the CW problem with Coriolis terms (physics_refs.md
// section 6): dr'' + G dr' + H dr = 0, A = [[0, I], [-H, -G]], G = 2N [[0,-1,0],[1,0,0],[0,0,0]].
#include <array>
#include <complex>
#include <string>

#include "kernels/physics/vec3.h"

namespace eglider {

enum class StabilityClass {
  kStable,                // H positive definite: an energy minimum, robust to damping
  kGyroscopicallyStable,  // two negative curvatures held by Coriolis: linearly only
  kUnstable,
};

struct StabilityResult {
  std::array<double, 3> hessian_eigenvalues_s2;                  // ascending
  std::array<std::complex<double>, 6> linear_eigenvalues_rad_s;  // of A, by decreasing real part
  StabilityClass stability;
  // The three modes of the linearisation, saddles first: "saddle", "center", "focus" (a complex
  // quadruple, counted once per pair of roots of P) or "null" (a zero root): e.g.
  // "saddle x center x center" for the Hill points.
  std::string mode_type;
  int negative_curvatures;  // Hessian eigenvalues below zero
};

StabilityResult classify_equilibrium(const Mat3& hessian_s2, double mean_motion_rad_s);

// "stable", "gyroscopically_stable", "unstable": the names in JSON and HDF5 outputs.
const char* stability_class_name(StabilityClass stability);

// The study's test along the sub-solar axis (eq. 45-46): d2U/dx2 > 0.
inline bool stable_along_x(const Mat3& hessian_s2) {
  return hessian_s2.m[0][0] > 0.0;
}

}  // namespace eglider
