// Nice ticks for known ranges: 1-2-5 steps on linear axes, decades on log axes, and the
// tick values exact (0.6, not 0.6000000000000001).
#include <catch2/catch.hpp>

#include <vector>

#include "analysis/report/plot/number_format.h"
#include "analysis/report/plot/ticks.h"

namespace eglider::plot {
namespace {

using Ticks = std::vector<double>;
using Labels = std::vector<std::string>;

TEST_CASE("the unit interval ticks by 0.2 and the values are exact") {
  const NiceRange range = nice_range(0.0, 1.0, 6);
  CHECK(range.lo == 0.0);
  CHECK(range.hi == 1.0);
  CHECK(range.step == 0.2);
  CHECK(linear_ticks(0.0, 1.0, 6) == Ticks{0.0, 0.2, 0.4, 0.6, 0.8, 1.0});
  CHECK(linear_ticks(0.0, 1.0, 5) == Ticks{0.0, 0.2, 0.4, 0.6, 0.8, 1.0});
  CHECK(format_tick_labels(linear_ticks(0.0, 1.0, 6)) ==
        Labels{"0", "0.2", "0.4", "0.6", "0.8", "1"});
}

TEST_CASE("a range of thousandths widens to 0 .. 0.01 by 0.002") {
  const NiceRange range = nice_range(0.0013, 0.0087, 5);
  CHECK(range.lo == 0.0);
  CHECK(range.hi == 0.01);
  CHECK(range.step == 0.002);
  CHECK(linear_ticks(0.0013, 0.0087, 5) == Ticks{0.002, 0.004, 0.006, 0.008});
  CHECK(format_tick_labels(linear_ticks(range.lo, range.hi, 5)) ==
        Labels{"0", "0.002", "0.004", "0.006", "0.008", "0.01"});
}

TEST_CASE("a range across zero widens to -50 .. 150 by 50") {
  const NiceRange range = nice_range(-42.0, 112.0, 5);
  CHECK(range.lo == -50.0);
  CHECK(range.hi == 150.0);
  CHECK(range.step == 50.0);
  CHECK(linear_ticks(-42.0, 112.0, 5) == Ticks{0.0, 50.0, 100.0});
  CHECK(linear_ticks(range.lo, range.hi, 5) == Ticks{-50.0, 0.0, 50.0, 100.0, 150.0});
}

TEST_CASE("widening stays close to the data") {
  const NiceRange range = nice_range(0.0, 1045.0, 6);
  CHECK(range.hi == 1200.0);
  CHECK(range.step == 200.0);
}

TEST_CASE("tick counts stay near the target over many magnitudes") {
  for (const double span : {3e-9, 0.07, 1.0, 17.0, 640.0, 2.5e4, 9e12}) {
    for (const int target : {4, 6, 10}) {
      const std::size_t count = linear_ticks(-0.3 * span, 0.7 * span, target).size();
      CHECK(count >= static_cast<std::size_t>(target) / 2);
      CHECK(count <= static_cast<std::size_t>(target) * 2 + 1);
    }
  }
}

TEST_CASE("a log axis from 1e-3 to 1e2 ticks at the decades") {
  const Ticks ticks = log_ticks(1e-3, 1e2, 6);
  CHECK(ticks == Ticks{1e-3, 1e-2, 1e-1, 1.0, 10.0, 100.0});
  CHECK(format_tick_labels(ticks) == Labels{"0.001", "0.01", "0.1", "1", "10", "100"});
}

TEST_CASE("a log axis over many decades ticks every other decade in scientific notation") {
  const Ticks ticks = log_ticks(1e-6, 1e3, 6);
  CHECK(ticks == Ticks{1e-6, 1e-4, 1e-2, 1.0, 100.0});
  CHECK(format_tick_labels(ticks) == Labels{"1e-6", "1e-4", "1e-2", "1e0", "1e2"});
}

TEST_CASE("a log axis within one decade falls back to linear ticks") {
  CHECK(log_ticks(2.0, 8.0, 6) == Ticks{2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0});
}

TEST_CASE("log minor ticks are 2..9 times each decade and vanish over wide ranges") {
  const Ticks minor = log_minor_ticks(1.0, 100.0);
  REQUIRE(minor.size() == 16);
  CHECK(minor.front() == 2.0);
  CHECK(minor[7] == 9.0);
  CHECK(minor[8] == 20.0);
  CHECK(minor.back() == 90.0);
  CHECK(log_minor_ticks(1e-9, 1.0).empty());
}

TEST_CASE("log ranges widen outwards to whole decades") {
  double lo = 0.0042;
  double hi = 37.0;
  widen_to_decades(&lo, &hi);
  CHECK(lo == 1e-3);
  CHECK(hi == 100.0);
  lo = hi = 1.0;
  widen_to_decades(&lo, &hi);
  CHECK(lo == 1.0);
  CHECK(hi == 10.0);
}

TEST_CASE("ticks reject ranges they cannot divide") {
  CHECK_THROWS_AS(nice_range(1.0, 1.0, 5), std::invalid_argument);
  CHECK_THROWS_AS(linear_ticks(0.0, 1.0, 1), std::invalid_argument);
  CHECK_THROWS_AS(log_ticks(0.0, 1.0, 5), std::invalid_argument);
}

}  // namespace
}  // namespace eglider::plot
