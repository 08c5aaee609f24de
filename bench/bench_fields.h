#pragma once
// The benchmark's models, fields and initial states, all built with eglider's own host code: the
// built-in default campaign (campaigns/default.toml) through the campaign loader and the model
// factory, and the synthetic pic-like field.
#include <memory>
#include <vector>

#include "fields/field_data.h"
#include "host/model/campaign_settings.h"
#include "kernels/fields/analytic_fields.h"
#include "kernels/physics/dynamics.h"
#include "kernels/physics/state.h"

namespace eglider::bench {

// campaigns/default.toml as eglider run reads it without a campaign file.
CampaignSettings default_campaign();

// make_dynamics_model(default_campaign()): CW frame (1 AU, 365.25 d), point-mass gravity
// (mu = 0.0017 m^3/s^2), cannonball SRP without shadow, Q/M = -6.56417e-5 C/kg.
DynamicsModel default_model();

// The default campaign's hover point, RIC (-42, 0, 0) m.
Vec3 hover_point_m();

// W1's uniform field: E along x chosen so that the default model is in force balance at the
// hover point (gravity + SRP + tidal + Q/M E = 0), so clustered samples hover there.
UniformField balanced_uniform_field(const DynamicsModel& model);

// The study's pic-like field on study_grid() (121 x 31 x 31 nodes of 1.4 m, quarter domain),
// through make_campaign_field, i.e. make_synthetic_model("pic-like") + generate_synthetic_field.
std::shared_ptr<const FieldData> study_field();

// The pic-like model on a full-domain grid of nodes^3 nodes (symmetry none, spacing 0.5 m,
// RIC x in [-70, 57.5] m, y and z in [-63.75, 63.75] m for 256^3): node values from the model's
// own evaluate(), filled by all host threads, in generate_synthetic_field's node layout.
std::shared_ptr<const FieldData> big_field(int nodes_per_axis);

// The RIC box a grid covers, mirrored halves included.
struct Box {
  Vec3 lo, hi;
};
Box domain_box_ric(const GridGeometry& g);

// Clustered: the default campaign's insertion errors around the hover point (normal, 0.5 m and
// 1e-4 m/s per axis). Dispersed: positions uniform over `box` (0.5 cell inside its faces) outside
// a sphere of min_radius_m, at rest or (speed_m_s > 0) moving in a uniformly random direction.
// Fixed seeds: every backend gets the same states.
std::vector<TranslationalState> clustered_states(long long n, unsigned long long seed);
std::vector<TranslationalState> dispersed_states(long long n, const Box& box, double margin_m,
                                                 double min_radius_m, unsigned long long seed,
                                                 double speed_m_s = 0.0);

// Per-sample charge-to-mass ratios: nominal x N(1, rel_sigma) ("hover"), or nominal x
// U(low, high) ("divergent").
std::vector<double> normal_qm(long long n, double nominal, double rel_sigma,
                              unsigned long long seed);
std::vector<double> uniform_qm(long long n, double nominal, double low, double high,
                               unsigned long long seed);

}  // namespace eglider::bench
