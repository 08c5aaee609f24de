#pragma once
// Settings -> models: turns a resolved campaign into the plain-data models the physics core runs.
#include <variant>

#include "fields/analytic_fields.h"
#include "host/campaign/campaign_settings.h"
#include "kernels/physics/dynamics.h"
#include "kernels/propagate.h"

namespace eglider {

using AnalyticField = std::variant<NoField, UniformField>;

HeliocentricOrbit make_heliocentric_orbit(const OrbitSection& orbit);
DynamicsModel make_dynamics_model(const CampaignSettings& settings);
PropagationSettings make_propagation_settings(const CampaignSettings& settings);
// Throws InputError for field sources this build cannot sample yet (file, synthetic).
AnalyticField make_analytic_field(const CampaignSettings& settings);
TranslationalState make_initial_state(const CampaignSettings& settings);

}  // namespace eglider
