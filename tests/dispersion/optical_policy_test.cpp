// normalize_optical: the policy that keeps dispersed optical coefficients summing to 1
// (docs/dispersions.md, "Optical coefficients").
#include <catch2/catch.hpp>

#include <random>

#include "kernels/dispersion/draw_sample.h"

namespace eglider {
namespace {

constexpr unsigned kAbs = dispersion_bit(DispersionTargetId::kCAbs);
constexpr unsigned kSpec = dispersion_bit(DispersionTargetId::kCSpec);
constexpr unsigned kDiff = dispersion_bit(DispersionTargetId::kCDiff);
static_assert(kSpec == 2 * kAbs && kDiff == 4 * kAbs, "the random masks below rely on this");

struct Optical {
  double abs, spec, diff;
};

Optical normalized(unsigned mask, Optical c) {
  normalize_optical(mask, &c.abs, &c.spec, &c.diff);
  return c;
}

TEST_CASE("nothing dispersed leaves the coefficients alone", "[dispersion]") {
  const Optical c = normalized(dispersion_bit(DispersionTargetId::kMass), {0.2, 0.3, 0.4});
  CHECK(c.abs == 0.2);
  CHECK(c.spec == 0.3);
  CHECK(c.diff == 0.4);
}

TEST_CASE("undispersed coefficients absorb the difference in proportion", "[dispersion]") {
  // Nominal 0.14 / 0.43 / 0.43; c_spec drawn 0.53: the other two share 0.47 as 0.14 : 0.43.
  const Optical c = normalized(kSpec, {0.14, 0.53, 0.43});
  CHECK(c.spec == 0.53);
  CHECK(c.abs == Approx(0.47 * 0.14 / 0.57).epsilon(1e-15));
  CHECK(c.diff == Approx(0.47 * 0.43 / 0.57).epsilon(1e-15));
  CHECK(c.abs + c.spec + c.diff == Approx(1.0).epsilon(1e-15));
  // Two dispersed, one left to absorb: the draws are kept exactly.
  const Optical d = normalized(kAbs | kDiff, {0.1, 0.43, 0.6});
  CHECK(d.abs == 0.1);
  CHECK(d.diff == 0.6);
  CHECK(d.spec == Approx(0.3).epsilon(1e-14));
}

TEST_CASE("dispersed draws are clamped to 0 to 1 first", "[dispersion]") {
  const Optical c = normalized(kAbs, {-0.05, 0.5, 0.5});
  CHECK(c.abs == 0.0);
  CHECK(c.spec == Approx(0.5).epsilon(1e-15));
  CHECK(c.diff == Approx(0.5).epsilon(1e-15));
}

TEST_CASE("over-budget draws are renormalised and the undispersed set to 0", "[dispersion]") {
  const Optical c = normalized(kSpec | kDiff, {0.14, 0.7, 0.6});
  CHECK(c.abs == 0.0);
  CHECK(c.spec == Approx(0.7 / 1.3).epsilon(1e-15));
  CHECK(c.diff == Approx(0.6 / 1.3).epsilon(1e-15));
}

TEST_CASE("with nothing to absorb the rest, all three are renormalised", "[dispersion]") {
  // All dispersed.
  const Optical all = normalized(kAbs | kSpec | kDiff, {0.2, 0.2, 0.1});
  CHECK(all.abs == Approx(0.4).epsilon(1e-15));
  CHECK(all.spec == Approx(0.4).epsilon(1e-15));
  CHECK(all.diff == Approx(0.2).epsilon(1e-15));
  // c_abs dispersed alone while the nominal reflectivities are 0: it can only be 1.
  const Optical alone = normalized(kAbs, {0.93, 0.0, 0.0});
  CHECK(alone.abs == 1.0);
  CHECK(alone.spec == 0.0);
  CHECK(alone.diff == 0.0);
  // Every dispersed draw clamped to 0 and nothing else: a black surface.
  const Optical black = normalized(kAbs | kSpec | kDiff, {-0.1, -0.2, 0.0});
  CHECK(black.abs == 1.0);
  CHECK(black.spec == 0.0);
  CHECK(black.diff == 0.0);
}

TEST_CASE("the policy always yields fractions between 0 and 1 that sum to 1", "[dispersion]") {
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> draw(-0.3, 1.3);
  std::uniform_real_distribution<double> nominal(0.0, 1.0);
  for (int i = 0; i < 20000; ++i) {
    const unsigned mask = static_cast<unsigned>(rng() % 8) * kAbs;
    const double a = nominal(rng), s = nominal(rng) * (1.0 - a);
    Optical c{a, s, 1.0 - a - s};
    if (mask & kAbs)
      c.abs = draw(rng);
    if (mask & kSpec)
      c.spec = draw(rng);
    if (mask & kDiff)
      c.diff = draw(rng);
    c = normalized(mask, c);
    INFO("mask " << mask << ": " << c.abs << ", " << c.spec << ", " << c.diff);
    for (double v : {c.abs, c.spec, c.diff}) {
      REQUIRE(v >= 0.0);
      REQUIRE(v <= 1.0);
    }
    REQUIRE(c.abs + c.spec + c.diff == Approx(1.0).epsilon(1e-14));
  }
}

}  // namespace
}  // namespace eglider
