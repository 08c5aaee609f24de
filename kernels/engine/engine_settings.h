#pragma once
// Everything a Monte Carlo sample needs besides its field and its draws: the nominal models and
// the nominal values of every dispersible parameter. Plain data, copied to the device whole.
#include "kernels/engine/hold_tracker.h"
#include "kernels/physics/dynamics.h"
#include "kernels/propagate.h"

namespace eglider {

struct NominalParameters {
  Vec3 position_m;
  Vec3 velocity_m_s;
  double charge_C;
  double charge_to_mass_C_kg;
  bool charge_given_in_coulomb;  // true: Q stays fixed when the mass is dispersed; false: Q/M does
  double mass_kg;
  double radius_m;
  double c_abs, c_spec, c_diff;
  double field_scale;
  double semi_major_axis_au;
  double true_anomaly0_deg;
  // The body's rotational elements, for samples that disperse them (docs/physics.md).
  double spin_axis_ra_deg, spin_axis_dec_deg, prime_meridian_deg, rotation_rate_deg_per_day;
  double rotation_epoch_offset_days;  // the campaign's t = 0 minus the epoch of W0
};

struct EngineSettings {
  DynamicsModel nominal_model;
  NominalParameters nominal;
  bool srp_enabled;
  double flux_1au_W_m2;
  PropagationSettings propagation;
  HoldRegion hold;
};

}  // namespace eglider
