// Phi, Phi^-1 and the portable exp / log they are built on, against independent references:
// values computed with mpmath at 40 digits (Phi = ncdf; Phi^-1 by root finding on
// ln ncdf(x) = ln p, exact for the double p given), and glibc's exp / log (< 1 ulp).
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>

#include "kernels/dispersion/normal_distribution.h"
#include "kernels/dispersion/random_streams.h"

namespace eglider {
namespace {

// Both approximations are good to ~6e-16 relative (measured against 5000 mpmath points while
// writing them); 4e-15 leaves room for rounding and still catches a wrong coefficient digit.
constexpr double kRelativeTolerance = 4e-15;

struct Reference {
  double x;
  double value;
};

double ulps_apart(double a, double b) {
  if (a == b)
    return 0.0;
  const double ulp =
      std::nextafter(std::fabs(b), std::numeric_limits<double>::infinity()) - std::fabs(b);
  return std::fabs(a - b) / ulp;
}

TEST_CASE("Phi matches mpmath from the far lower tail to the upper tail", "[dispersion]") {
  const Reference references[] = {
      {-37.0, 5.7255712225245768e-300},  // Cody's last interval
      {-30.0, 4.9067139271481871e-198},
      {-20.0, 2.7536241186062337e-89},
      {-10.0, 7.6198530241605261e-24},
      {-8.0, 6.22096057427178e-16},
      {-6.0, 9.8658764503769814e-10},
      {-5.656854248, 7.7086290171404708e-9},  // the interval boundary sqrt(32)
      {-5.0, 2.8665157187919391e-7},
      {-3.0, 0.0013498980316300945},
      {-1.5, 0.066807201268858066},
      {-0.66291, 0.25369409838973994},  // the central interval's edge
      {-0.5, 0.3085375387259869},
      {-0.1, 0.46017216272297102},
      {0.0, 0.5},
      {0.3, 0.61791142218895263},
      {0.66291, 0.74630590161026006},
      {1.0, 0.84134474606854295},
      {2.5, 0.99379033467422386},
      {5.0, 0.99999971334842812},
      {8.0, 0.99999999999999938},
  };
  for (const Reference& r : references) {
    INFO("x = " << r.x);
    CHECK(normal_cdf(r.x) == Approx(r.value).epsilon(kRelativeTolerance).margin(0.0));
  }
  CHECK(normal_cdf(-40.0) == 0.0);
  CHECK(normal_cdf(40.0) == 1.0);
}

TEST_CASE("Phi^-1 matches mpmath down to p = 1e-300 and up to 1 - 2^-53", "[dispersion]") {
  const Reference references[] = {
      {1e-300, -37.047096299361199},
      {1e-100, -21.273453560965324},
      {1e-20, -9.2623400897984076},
      {1e-10, -6.361340902404056},
      {1e-05, -4.2648907939228246},
      {0.001, -3.0902323061678135},
      {0.02, -2.053748910631823},
      {0.075, -1.4395314709384559},  // the central region's edge
      {0.0751, -1.43882539275254},
      {0.3, -0.52440051270804082},
      {0.6, 0.25334710313579974},
      {0.924, 1.4325027208258119},
      {0.975, 1.959963984540054},
      {0.999, 3.0902323061678133},
      {1.0 - std::ldexp(1.0, -40), 7.0477002566644087},
      {1.0 - std::ldexp(1.0, -53), 8.2095361516013869},
  };
  for (const Reference& r : references) {
    INFO("p = " << r.x);
    CHECK(normal_quantile(r.x) == Approx(r.value).epsilon(kRelativeTolerance).margin(0.0));
  }
  CHECK(normal_quantile(0.5) == 0.0);
  CHECK(normal_quantile(0.0) == -std::numeric_limits<double>::infinity());
  CHECK(normal_quantile(1.0) == std::numeric_limits<double>::infinity());
}

TEST_CASE("Phi^-1 inverts Phi over the whole lower half", "[dispersion]") {
  // |dx| = |dp| / phi(x): a relative error e in p moves x by e Phi(x) / phi(x) < 1.3 e, so
  // 1e-13 allows both functions' errors with margin. (Above the mean Phi = 1 - Q keeps only
  // Q's absolute accuracy, so a round trip there is not a test of either function.)
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> x_range(-37.0, 0.0);
  for (int i = 0; i < 2000; ++i) {
    const double x = x_range(rng);
    INFO("x = " << x);
    CHECK(normal_quantile(normal_cdf(x)) == Approx(x).epsilon(1e-13).margin(1e-13));
  }
}

TEST_CASE("Phi^-1 of the open uniforms is exactly antisymmetric", "[dispersion]") {
  // The uniform grid is symmetric about 1/2 and 1 - u is exact, so the draws of u and 1 - u are
  // exact negatives: the normal draws have no rounding bias in their mean.
  std::mt19937_64 rng(11);
  for (int i = 0; i < 2000; ++i) {
    const double u = open_uniform(rng());
    REQUIRE(normal_quantile(1.0 - u) == -normal_quantile(u));
  }
}

TEST_CASE("portable exp and log agree with glibc to 1 ulp", "[dispersion]") {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> exp_argument(-708.0, 709.0);
  std::uniform_real_distribution<double> log_exponent(-740.0, 709.0);
  std::uniform_real_distribution<double> near_one(0.5, 2.0);
  double worst_exp = 0.0, worst_log = 0.0;
  for (int i = 0; i < 100000; ++i) {
    const double x = exp_argument(rng);
    worst_exp = std::max(worst_exp, ulps_apart(exp_rn(x), std::exp(x)));
    const double y = std::exp(log_exponent(rng));
    worst_log = std::max(worst_log, ulps_apart(log_rn(y), std::log(y)));
    const double z = near_one(rng);
    worst_log = std::max(worst_log, ulps_apart(log_rn(z), std::log(z)));
  }
  CHECK(worst_exp <= 1.0);
  CHECK(worst_log <= 1.0);

  CHECK(exp_rn(0.0) == 1.0);
  CHECK(log_rn(1.0) == 0.0);
  CHECK(exp_rn(-800.0) == 0.0);
  CHECK(exp_rn(710.5) == std::numeric_limits<double>::infinity());
  // Subnormal results and arguments.
  CHECK(ulps_apart(exp_rn(-740.0), std::exp(-740.0)) <= 1.0);
  CHECK(ulps_apart(log_rn(4.9406564584124654e-324), std::log(4.9406564584124654e-324)) <= 1.0);
  CHECK(ulps_apart(log_rn(1e-310), std::log(1e-310)) <= 1.0);
}

}  // namespace
}  // namespace eglider
