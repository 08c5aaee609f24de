#include "host/model/spacecraft_charge.h"

#include <fmt/format.h>

#include "kernels/physics/spacecraft_potential.h"

namespace eglider {

double spacecraft_potential_V(const SpacecraftSection& spacecraft, double charge_to_mass_C_kg) {
  return isolated_sphere_potential_V(charge_to_mass_C_kg * spacecraft.mass_kg, spacecraft.radius_m);
}

std::string spacecraft_charge_line(const SpacecraftSection& spacecraft) {
  return fmt::format(
      "Q = {:.6g} C, Q/M = {:.6g} C/kg, potential {:.6g} V (isolated sphere in "
      "vacuum, R = {:.6g} m)",
      spacecraft.charge_C, spacecraft.charge_to_mass_C_kg, spacecraft.potential_V,
      spacecraft.radius_m);
}

nlohmann::ordered_json spacecraft_charge_json(const SpacecraftSection& spacecraft) {
  return {{"charge_C", spacecraft.charge_C},
          {"charge_to_mass_C_kg", spacecraft.charge_to_mass_C_kg},
          {"potential_V", spacecraft.potential_V},
          {"potential_note", kSpacecraftPotentialNote}};
}

}  // namespace eglider
