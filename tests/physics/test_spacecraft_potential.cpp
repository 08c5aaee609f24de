// The isolated conducting sphere: C = 4 pi eps0 R, V = Q / C, against the closed form computed
// here from CODATA 2018 eps0 and against a hand value (1 nC on a 1 m sphere).
#include <catch2/catch.hpp>

#include "kernels/physics/spacecraft_potential.h"

namespace eglider {
namespace {

// CODATA 2018 vacuum permittivity, written out here so the test does not read the constant it
// checks.
constexpr double kEps0_F_m = 8.8541878128e-12;
constexpr double kPi = 3.14159265358979323846;

TEST_CASE("Isolated sphere capacitance and potential follow the closed form", "[potential]") {
  // The study's spacecraft: R = 0.065 m, Q = -6.72e-6 C (Q/M ~ -5.05e-6 C/kg x 1.33 kg).
  const double radius_m = 0.065;
  const double charge_C = -6.72e-6;
  const double capacitance_F = 4.0 * kPi * kEps0_F_m * radius_m;
  CHECK(isolated_sphere_capacitance_F(radius_m) == Approx(capacitance_F).epsilon(1e-15));
  CHECK(isolated_sphere_potential_V(charge_C, radius_m) ==
        Approx(charge_C / capacitance_F).epsilon(1e-15));
  // About -0.93 MV: megavolts, the order the study's hover charge implies.
  CHECK(isolated_sphere_potential_V(charge_C, radius_m) == Approx(-9.2918e5).epsilon(1e-4));
}

TEST_CASE("One nanocoulomb on a one-metre sphere is 8.98755 V", "[potential]") {
  // 1e-9 / (4 pi eps0) = 1e-9 k_e, with k_e = 8.9875517923e9 N m^2 C^-2.
  CHECK(isolated_sphere_potential_V(1e-9, 1.0) == Approx(8.98755).epsilon(1e-6));
}

TEST_CASE("Charge from potential inverts potential from charge", "[potential]") {
  for (double radius_m : {0.065, 1.0, 3.5}) {
    for (double potential_V : {-9.3e5, -1.0, 0.0, 42.0, 2.0e6}) {
      const double charge_C = isolated_sphere_charge_C(potential_V, radius_m);
      CHECK(isolated_sphere_potential_V(charge_C, radius_m) ==
            Approx(potential_V).epsilon(1e-15).margin(1e-300));
    }
  }
}

}  // namespace
}  // namespace eglider
