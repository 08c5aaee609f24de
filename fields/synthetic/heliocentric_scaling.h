#pragma once
// Heliocentric scaling of a synthetic field's plasma (docs/heliocentric-scaling.md): a model's
// parameters describe the plasma at 1 AU, the study's; at d AU they follow stated solar-wind laws
// (physics_refs.md section 3) and the model is generated again from the scaled parameters. Beyond
// the study, which holds the field fixed; off by default.
#include <string>

#include <nlohmann/json.hpp>

namespace eglider {

// The plasma at 1 AU that the laws start from (physics_refs.md, the derived reference numbers:
// the study's solar wind and photoelectrons) and the one free exponent.
struct SolarWindScalingLaw {
  double electron_temperature_exponent = 0.5;  // a_e in T_e ~ d^-a_e (0.3 fast to 0.6 slow wind)
};
inline constexpr double kScalingReferenceAu = 1.0;
inline constexpr double kSolarWindDensity1Au_m3 = 5.6e6;
inline constexpr double kSolarWindElectronTemperature1Au_eV = 15.0;
inline constexpr double kSolarWindSpeed_m_s = 4.0e5;         // constant with distance
inline constexpr double kPhotoelectronTemperature_eV = 2.2;  // set by the solar spectrum: constant
inline constexpr double kPhotoelectronDensity1Au_m3 = 64e6;  // at the sub-solar surface

// sqrt(eps0 T / (n e)) with T in eV (kT/e in volts), m.
double debye_length_m(double density_m3, double temperature_eV);

// What the laws give at d AU, relative to 1 AU.
struct PlasmaScaling {
  double distance_au;
  double density_factor;                     // n_sw and n_pe0 ~ d^-2
  double electron_temperature_factor;        // T_e ~ d^-a_e
  double photoelectron_debye_length_factor;  // lambda_pe ~ d (T_pe constant)
  double solar_wind_debye_length_factor;     // lambda_De ~ d^((2 - a_e)/2)
  double ion_sound_speed_factor;             // c_s ~ sqrt(T_e); the wind speed is constant
  // Current balance on the sunlit surface, phi_s = T_pe ln(J_ph / (J_e - J_i)): J_ph and the
  // densities go as d^-2, J_e = e n v_the/4 also with sqrt(T_e), J_i = e n V; so phi_s moves by
  // T_pe ln((rho_1 - 1) / (rho_d - 1)), rho = J_e / J_i = v_the / (4 V).
  double sunlit_potential_shift_V;
};

// InputError when d is not > 0, or where the sunlit current balance has no solution (J_e <= J_i:
// beyond about 7 AU for a_e = 0.5).
PlasmaScaling solar_wind_scaling(const SolarWindScalingLaw& law, double distance_au);

// The model's resolved parameters at 1 AU -> those at d AU. Each parameter name has one law:
// photoelectron lengths ~ lambda_pe, solar-wind Debye lengths ~ lambda_De, the sunlit surface
// potential by the current balance, electron-set potentials (shadowed surface, wake) ~ T_e, the
// wake's Mach cone and length from c_s; shapes and resolutions stay. A parameter with no law is
// refused (InputError naming the model and the parameter), so a new model cannot be scaled
// silently wrong.
nlohmann::ordered_json scale_model_parameters(const std::string& model,
                                              const nlohmann::ordered_json& parameters_1au,
                                              const PlasmaScaling& scaling);

// What every output records: the laws, the constants, the distance and the factors.
nlohmann::ordered_json describe_plasma_scaling(const SolarWindScalingLaw& law,
                                               const PlasmaScaling& scaling);

}  // namespace eglider
