// Kepler's equation and the anomaly conversions of kernels/physics/orbit.h.
#include <catch2/catch.hpp>

#include <cmath>

#include "kernels/physics/constants.h"
#include "kernels/physics/orbit.h"
#include "tests/physics/physics_test_support.h"

namespace eglider {
namespace {

using constants::kPi;
using test::report;

// Angle difference reduced to (-pi, pi].
double wrap_angle(double a) {
  return std::remainder(a, 2.0 * kPi);
}

TEST_CASE("Kepler solver residual across M in -10pi..10pi and e in 0..0.99", "[kepler]") {
  const double eccentricities[] = {0.0, 1e-6, 0.01, 0.1, 0.3, 0.5, 0.7, 0.9, 0.95, 0.98, 0.99};
  double worst_residual = 0.0;
  for (double e : eccentricities) {
    for (int i = 0; i <= 4000; ++i) {
      // 4001 points over [-10 pi, 10 pi], plus the end points and the multiples of pi exactly.
      const double m = -10.0 * kPi + 20.0 * kPi * i / 4000.0;
      const double ecc = solve_kepler_eccentric_anomaly(m, e);
      // Kepler's equation itself is the reference. |M| <= 31.4 has an ulp of 3.6e-15, so the
      // residual of E - e sin E - M, evaluated in double, has a floor of a few ulps: 1e-14.
      const double residual = std::fabs(ecc - e * std::sin(ecc) - m);
      worst_residual = std::fmax(worst_residual, residual);
      INFO("e " << e << " M " << m << " E " << ecc << " residual " << residual);
      REQUIRE(residual < 1e-14);
      // The same revolution as M: E - M = e sin E, so |E - M| <= e.
      REQUIRE(std::fabs(ecc - m) <= e + 1e-14);
    }
  }
  // Edge cases: M = 0 (sin M = 0 in Danby's start), tiny |M|, +-pi and just inside, whole
  // revolutions. Same residual bound.
  const double edges[] = {
      0.0,         1e-300,           -1e-300,      1e-12,     -1e-12,     kPi,
      -kPi,        kPi - 1e-12,      -kPi + 1e-12, 2.0 * kPi, -2.0 * kPi, 10.0 * kPi,
      -10.0 * kPi, 3.0 * kPi + 1e-9, 1.0,          -2.5};
  for (double e : eccentricities) {
    for (double m : edges) {
      const double ecc = solve_kepler_eccentric_anomaly(m, e);
      INFO("e " << e << " M " << m << " E " << ecc);
      CHECK(std::fabs(ecc - e * std::sin(ecc) - m) < 1e-14);
    }
  }
  report("[kepler] worst residual |E - e sinE - M| = %.3e", worst_residual);
}

TEST_CASE("Kepler solver is continuous and increasing in M", "[kepler]") {
  // dE/dM = 1 / (1 - e cos E) > 0: E(M) must increase through every revolution boundary (the
  // solver reduces M to (-pi, pi] internally and must restore the revolutions).
  for (double e : {0.0, 0.5, 0.9, 0.99}) {
    double previous = solve_kepler_eccentric_anomaly(-7.0 * kPi, e);
    for (int i = 1; i <= 14000; ++i) {
      const double m = -7.0 * kPi + 14.0 * kPi * i / 14000.0;
      const double ecc = solve_kepler_eccentric_anomaly(m, e);
      INFO("e " << e << " M " << m);
      REQUIRE(ecc > previous);
      // Step in E at most dM / (1 - e) (the largest slope, at perihelion), plus rounding.
      REQUIRE(ecc - previous <= (kPi / 1000.0) / (1.0 - e) * (1.0 + 1e-9) + 1e-13);
      previous = ecc;
    }
  }
}

TEST_CASE("Anomaly conversions round-trip", "[kepler]") {
  double worst_true = 0.0, worst_mean = 0.0;
  for (double e : {0.0, 0.1, 0.5, 0.9, 0.99}) {
    for (int i = 0; i <= 720; ++i) {
      const double theta = -kPi + 2.0 * kPi * i / 720.0 + 1e-3;  // avoids theta = +-pi exactly
      // Closed form: tan(E/2) = sqrt((1-e)/(1+e)) tan(theta/2), then M = E - e sin E.
      const double ecc_ref =
          2.0 * std::atan(std::sqrt((1.0 - e) / (1.0 + e)) * std::tan(0.5 * theta));
      const double mean_ref = ecc_ref - e * std::sin(ecc_ref);
      const double mean = mean_from_true_anomaly(theta, e);
      // The mean anomaly is defined modulo 2 pi; mean_from_true_anomaly works in (-pi, pi] for
      // theta in that range. 1e-13 rad: rounding of the half-angle formulas (ulp(pi) = 4e-16,
      // amplified by dE/dtheta <= sqrt((1+e)/(1-e)) = 14 at e = 0.99).
      worst_mean = std::fmax(worst_mean, std::fabs(wrap_angle(mean - mean_ref)));
      INFO("e " << e << " theta " << theta);
      REQUIRE(std::fabs(wrap_angle(mean - mean_ref)) < 1e-13);
      // theta -> M -> E -> theta. dtheta/dM reaches (1+e)^2/(1-e^2)^1.5 = 141 at perihelion for
      // e = 0.99; with M ~ pi (ulp 4e-16) and the solver's 1e-15 stop, 1e-12 rad is the bound.
      const double back = true_from_eccentric_anomaly(solve_kepler_eccentric_anomaly(mean, e), e);
      worst_true = std::fmax(worst_true, std::fabs(wrap_angle(back - theta)));
      REQUIRE(std::fabs(wrap_angle(back - theta)) < 1e-12);
    }
  }
  report("[kepler] round trips: worst |dM| %.3e rad, worst |dtheta| %.3e rad", worst_mean,
         worst_true);
}

TEST_CASE("True anomaly from eccentric anomaly is continuous over revolutions", "[kepler]") {
  // theta and E coincide at every multiple of pi (perihelion and aphelion), for every e.
  for (double e : {0.0, 0.3, 0.9}) {
    for (int k = -6; k <= 6; ++k) {
      INFO("e " << e << " k " << k);
      // 1e-14 * |k pi|: rounding of the half-angle reduction at |E| <= 19.
      CHECK(true_from_eccentric_anomaly(k * kPi, e) ==
            Approx(k * kPi).margin(1e-14 * (1.0 + std::fabs(k * kPi))));
    }
  }
  // Closed form inside each revolution: theta = 2 atan(sqrt((1+e)/(1-e)) tan(E/2)) + 2 pi k.
  for (double e : {0.2, 0.8}) {
    for (int i = -1000; i <= 1000; ++i) {
      const double ecc = 0.0125 * i + 0.001;  // |E| <= 12.5: about two revolutions each way
      const double k = std::round(ecc / (2.0 * kPi));
      const double theta_ref = 2.0 * std::atan(std::sqrt((1.0 + e) / (1.0 - e)) *
                                               std::tan(0.5 * (ecc - 2.0 * kPi * k))) +
                               2.0 * kPi * k;
      INFO("e " << e << " E " << ecc);
      // 1e-12 rad: dtheta/dE <= sqrt((1+e)/(1-e)) = 3 times a few ulps of |E| ~ 12.
      REQUIRE(true_from_eccentric_anomaly(ecc, e) == Approx(theta_ref).margin(1e-12));
    }
  }
}

}  // namespace
}  // namespace eglider
