#include "fields/synthetic/heliocentric_scaling.h"

#include <cmath>
#include <string_view>

#include <fmt/format.h>

#include "host/base/errors.h"

namespace eglider {
namespace {

// CODATA 2018 (physics_refs.md's constants).
constexpr double kElementaryCharge_C = 1.602176634e-19;
constexpr double kVacuumPermittivity_F_m = 8.8541878128e-12;
constexpr double kElectronMass_kg = 9.1093837015e-31;
constexpr double kPi = 3.14159265358979323846;

// J_e / J_i = (e n v_the / 4) / (e n V), v_the = sqrt(8 kT_e / (pi m_e)): the density cancels.
double electron_to_ion_current_ratio(double electron_temperature_eV) {
  const double v_the =
      std::sqrt(8.0 * kElementaryCharge_C * electron_temperature_eV / (kPi * kElectronMass_kg));
  return v_the / (4.0 * kSolarWindSpeed_m_s);
}

enum class Law {
  kPhotoelectronLength,  // ~ lambda_pe
  kSolarWindLength,      // ~ lambda_De
  kSunlitPotential,      // + the current-balance shift
  kElectronPotential,    // ~ T_e
  kMachConeAngle,        // sin(alpha) = c_s / V
  kWakeLength,           // ~ V / c_s
  kElectronField,        // ~ T_e / lambda_De
  kUnchanged,            // shapes, resolutions, photoelectron-set potentials (T_pe constant)
};

struct ParameterLaw {
  std::string_view name;
  Law law;
};

// Every parameter of the synthetic models that have a plasma (debye-sphere, pic-like,
// study-calibrated).
constexpr ParameterLaw kParameterLaws[] = {
    {"photoelectron_debye_length_m", Law::kPhotoelectronLength},
    {"sheath_minimum_height_m", Law::kPhotoelectronLength},
    {"solar_wind_debye_length_m", Law::kSolarWindLength},
    {"debye_length_m", Law::kSolarWindLength},
    {"sunlit_surface_potential_V", Law::kSunlitPotential},
    {"dayside_potential_V", Law::kSunlitPotential},
    // In the wake and on the night side the ion flux is gone and electrons alone set the
    // floating potential: a fixed multiple of T_e.
    {"shadowed_surface_potential_V", Law::kElectronPotential},
    {"nightside_potential_V", Law::kElectronPotential},
    {"wake_depth_V", Law::kElectronPotential},
    {"wake_mach_cone_half_angle_deg", Law::kMachConeAngle},
    {"wake_length_m", Law::kWakeLength},
    // The sheath's minimum is set by the photoelectrons (T_pe constant).
    {"sheath_minimum_potential_V", Law::kUnchanged},
    // study-calibrated's fitted terms have no derivation of their own (docs/synthetic-fields.md);
    // each follows the plasma scale of the structure it stands for
    // (docs/heliocentric-scaling.md): the upstream field an electron presheath (T_e over
    // lambda_De, over a few lambda_De), the sunlit double layer the photoelectron cloud's edge
    // (T_pe, lambda_pe), the ion-focusing hump the reversal of the screened night-side field
    // (T_e, at and over fixed multiples of lambda_De: with the wake's V / c_s instead it could
    // not reverse the wider screened field beyond about 2 AU).
    {"extended_field_V_m", Law::kElectronField},
    {"extended_field_radius_m", Law::kSolarWindLength},
    {"extended_field_falloff_m", Law::kSolarWindLength},
    {"double_layer_step_V", Law::kUnchanged},
    {"double_layer_height_m", Law::kPhotoelectronLength},
    {"double_layer_thickness_m", Law::kPhotoelectronLength},
    {"ion_focus_potential_V", Law::kElectronPotential},
    {"ion_focus_length_m", Law::kSolarWindLength},
    {"ion_focus_radius_m", Law::kUnchanged},
    {"dark_field_reversal_x_m", Law::kSolarWindLength},
    {"terminator_width_mu", Law::kUnchanged},
    {"sheath_terminator_blend_mu", Law::kUnchanged},
    {"l_max", Law::kUnchanged},
    {"profile", Law::kUnchanged},
};

const ParameterLaw* find_law(std::string_view name) {
  for (const ParameterLaw& p : kParameterLaws) {
    if (p.name == name)
      return &p;
  }
  return nullptr;
}

double scaled_value(Law law, double value, const PlasmaScaling& s) {
  switch (law) {
    case Law::kPhotoelectronLength:
      return value * s.photoelectron_debye_length_factor;
    case Law::kSolarWindLength:
      return value * s.solar_wind_debye_length_factor;
    case Law::kSunlitPotential:
      return value + s.sunlit_potential_shift_V;
    case Law::kElectronPotential:
      return value * s.electron_temperature_factor;
    case Law::kMachConeAngle: {
      const double sine = std::sin(value * kPi / 180.0) * s.ion_sound_speed_factor;
      if (!(sine < 1.0)) {
        throw InputError(fmt::format(
            "field.plasma_scaling: at {} AU the ion sound speed reaches the solar-wind speed "
            "(the wake's Mach cone would open past 90 deg); the scaling does not apply there",
            s.distance_au));
      }
      return std::asin(sine) * 180.0 / kPi;
    }
    case Law::kWakeLength:
      return value / s.ion_sound_speed_factor;
    case Law::kElectronField:
      return value * s.electron_temperature_factor / s.solar_wind_debye_length_factor;
    case Law::kUnchanged:
    default:
      return value;
  }
}

}  // namespace

double debye_length_m(double density_m3, double temperature_eV) {
  return std::sqrt(kVacuumPermittivity_F_m * temperature_eV / (density_m3 * kElementaryCharge_C));
}

PlasmaScaling solar_wind_scaling(const SolarWindScalingLaw& law, double distance_au) {
  if (!(std::isfinite(distance_au) && distance_au > 0.0)) {
    throw InputError(fmt::format(
        "field.plasma_scaling: the heliocentric distance must be > 0 AU (got {})", distance_au));
  }
  const double a = law.electron_temperature_exponent;
  const double d = distance_au / kScalingReferenceAu;
  PlasmaScaling s{};
  s.distance_au = distance_au;
  s.density_factor = std::pow(d, -2.0);
  s.electron_temperature_factor = std::pow(d, -a);
  s.photoelectron_debye_length_factor = d;
  s.solar_wind_debye_length_factor = std::pow(d, (2.0 - a) / 2.0);
  s.ion_sound_speed_factor = std::pow(d, -a / 2.0);
  const double rho_1 = electron_to_ion_current_ratio(kSolarWindElectronTemperature1Au_eV);
  const double rho_d = electron_to_ion_current_ratio(kSolarWindElectronTemperature1Au_eV *
                                                     s.electron_temperature_factor);
  if (!(rho_d > 1.0)) {
    throw InputError(fmt::format(
        "field.plasma_scaling: at {} AU (T_e ~ d^-{}) the solar-wind electron current no longer "
        "exceeds the ion current on the sunlit surface, so its current balance (and the scaled "
        "surface potential) has no solution; use a smaller distance or exponent",
        distance_au, a));
  }
  s.sunlit_potential_shift_V =
      kPhotoelectronTemperature_eV * std::log((rho_1 - 1.0) / (rho_d - 1.0));
  return s;
}

nlohmann::ordered_json scale_model_parameters(const std::string& model,
                                              const nlohmann::ordered_json& parameters_1au,
                                              const PlasmaScaling& scaling) {
  nlohmann::ordered_json scaled = parameters_1au;
  if (!scaled.is_object() || scaled.empty()) {
    throw InputError(fmt::format(
        "field.plasma_scaling: synthetic model '{}' has no plasma parameters to scale; use it "
        "with plasma_scaling = \"none\"",
        model));
  }
  for (auto& [name, value] : scaled.items()) {
    const ParameterLaw* law = find_law(name);
    if (!law) {
      throw InputError(fmt::format(
          "field.plasma_scaling: parameter '{}' of synthetic model '{}' has no heliocentric "
          "scaling law (docs/heliocentric-scaling.md lists them); use plasma_scaling = \"none\"",
          name, model));
    }
    if (value.is_number() && law->law != Law::kUnchanged)
      value = scaled_value(law->law, value.get<double>(), scaling);
  }
  return scaled;
}

nlohmann::ordered_json describe_plasma_scaling(const SolarWindScalingLaw& law,
                                               const PlasmaScaling& s) {
  const double a = law.electron_temperature_exponent;
  return {
      {"law", "solar-wind"},
      {"reference_au", kScalingReferenceAu},
      {"distance_au", s.distance_au},
      {"assumptions",
       "the model's parameters are the plasma at 1 AU; densities (solar wind and photoelectrons) "
       "~ d^-2; T_e ~ d^-a_e; T_pe and the wind speed constant; lambda_pe ~ d, lambda_De ~ "
       "d^((2 - a_e)/2); sunlit surface potential from the current balance T_pe ln(J_ph / (J_e - "
       "J_i)); shadowed and wake potentials ~ T_e; the wake's Mach cone sin(alpha) = c_s / V and "
       "length ~ V / c_s, c_s ~ sqrt(T_e) (physics_refs.md section 3)"},
      {"electron_temperature_exponent", a},
      {"solar_wind_density_1au_m3", kSolarWindDensity1Au_m3},
      {"photoelectron_density_1au_m3", kPhotoelectronDensity1Au_m3},
      {"electron_temperature_1au_eV", kSolarWindElectronTemperature1Au_eV},
      {"photoelectron_temperature_eV", kPhotoelectronTemperature_eV},
      {"solar_wind_speed_m_s", kSolarWindSpeed_m_s},
      {"density_factor", s.density_factor},
      {"electron_temperature_factor", s.electron_temperature_factor},
      {"photoelectron_debye_length_factor", s.photoelectron_debye_length_factor},
      {"solar_wind_debye_length_factor", s.solar_wind_debye_length_factor},
      {"sunlit_potential_shift_V", s.sunlit_potential_shift_V}};
}

}  // namespace eglider
