#pragma once
// Analytic stand-ins for the study's PIC field (the PIC data are not public). A model is
// evaluated on the host to fill a grid; kernels only ever sample the grid.
#include <string>

#include <nlohmann/json.hpp>

#include "kernels/physics/vec3.h"

namespace eglider {

struct FieldPointValue {
  Vec3 e_field_V_m;
  double potential_V;
};

// One analytic model in RIC (m, V, V/m); the Sun is along s_hat = (-1, 0, 0).
// Outside the body E = -grad phi holds analytically. Models with a body also answer inside it
// (E = 0, phi = the surface value along the same direction) so that every node of a grid is
// finite and interpolation across the surface stays sane.
class SyntheticModel {
 public:
  virtual ~SyntheticModel() = default;
  virtual FieldPointValue evaluate(Vec3 r_ric_m) const = 0;
  // Every parameter the model accepts, with defaults filled in; feeding it back to
  // make_synthetic_model rebuilds the same model.
  virtual nlohmann::ordered_json resolved_parameters() const = 0;
  // Debye lengths and other plasma quantities the model assumes (empty when none).
  virtual nlohmann::ordered_json plasma_parameters() const = 0;
  virtual std::string name() const = 0;
};

}  // namespace eglider
