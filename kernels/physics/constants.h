#pragma once
// Physical constants (SI). Values: IAU 2012 (AU), IAU 2015 nominal (R_sun), DE430 (GM_sun),
// CODATA 2018 (G, eps0).
namespace eglider::constants {

constexpr double kPi = 3.14159265358979323846;
constexpr double kAstronomicalUnit_m = 1.495978707e11;
constexpr double kSunGravitationalParameter_m3_s2 = 1.32712440018e20;
constexpr double kSunRadius_m = 6.957e8;
constexpr double kSpeedOfLight_m_s = 299792458.0;
constexpr double kSolarFlux1Au_W_m2 = 1361.0;
constexpr double kSecondsPerDay = 86400.0;
constexpr double kGravitationalConstant_m3_kg_s2 = 6.67430e-11;
constexpr double kVacuumPermittivity_F_m = 8.8541878128e-12;

}  // namespace eglider::constants
