#pragma once
// The spacecraft's charge as every output states it: Q, Q/M and the potential it implies for the
// isolated conducting sphere of the campaign's radius (kernels/physics/spacecraft_potential.h;
// no plasma shielding, docs/physics.md "The spacecraft's potential").
#include <string>

#include <nlohmann/json.hpp>

#include "host/model/campaign_settings.h"

namespace eglider {

inline constexpr const char* kSpacecraftPotentialNote =
    "isolated conducting sphere in vacuum, V = Q / (4 pi eps0 R) at the nominal mass and radius; "
    "plasma shielding (which lowers it) is not modelled";

// The potential of a charge-to-mass ratio at the campaign's nominal mass and radius, V.
double spacecraft_potential_V(const SpacecraftSection& spacecraft, double charge_to_mass_C_kg);

// "Q = .. C, Q/M = .. C/kg, potential .. V (isolated sphere, R = .. m)": one line of text.
std::string spacecraft_charge_line(const SpacecraftSection& spacecraft);

// {charge_C, charge_to_mass_C_kg, potential_V, potential_note}.
nlohmann::ordered_json spacecraft_charge_json(const SpacecraftSection& spacecraft);

}  // namespace eglider
