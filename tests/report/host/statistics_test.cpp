// The report's statistics against hand-computed and textbook values: Kaplan-Meier with
// Greenwood's variance and the log-log band, Spearman's rho with ties, Wilson bins.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include <boost/math/distributions/normal.hpp>

#include "analysis/report/chi_square.h"
#include "analysis/report/kaplan_meier.h"
#include "analysis/report/proportion_bins.h"
#include "analysis/report/rank_correlation.h"

namespace eglider {
namespace {

constexpr double kZ95 = 1.959963984540054;

// The 6-MP group of Freireich et al. (1963), the classic Kaplan-Meier example (Klein and
// Moeschberger, Survival Analysis, 2nd ed., table 4.1A): weeks in remission, + censored:
// 6 6 6 6+ 7 9+ 10 10+ 11+ 13 16 17+ 19+ 20+ 22 23 25+ 32+ 32+ 34+ 35+.
// By hand, S(t_j) = prod (1 - d/n) and Greenwood SE = S sqrt(sum d / (n (n - d))):
//   t   n  d  S                          SE
//   6  21  3  18/21          = 0.857143  0.0764
//   7  17  1  S * 16/17      = 0.806723  0.0869
//  10  15  1  S * 14/15      = 0.752941  0.0963
//  13  12  1  S * 11/12      = 0.690196  0.1068
//  16  11  1  S * 10/11      = 0.627451  0.1141
//  22   7  1  S * 6/7        = 0.537815  0.1282
//  23   6  1  S * 5/6        = 0.448179  0.1346
// The log-log band S^exp(+-1.96 SE / |S ln S|) at t = 6 is [0.6197, 0.9516] and at t = 23
// [0.1881, 0.6801] (R's survfit with conf.type = "log-log" prints 0.620 0.952 and 0.188 0.680).
// The median is 23 (S first <= 0.5 there); its interval from the band is [13, not reached]
// (the lower band first reaches 0.5 at 13: 0.4316; the upper one never does).
struct Remission {
  std::vector<double> time{6,  6,  6,  6,  7,  9,  10, 10, 11, 13, 16,
                           17, 19, 20, 22, 23, 25, 32, 32, 34, 35};
  std::vector<bool> event{1, 1, 1, 0, 1, 0, 1, 0, 0, 1, 1, 0, 0, 0, 1, 1, 0, 0, 0, 0, 0};
};

TEST_CASE("Kaplan-Meier reproduces the 6-MP leukaemia table", "[report]") {
  const Remission data;
  const KaplanMeierCurve curve = kaplan_meier(data.time, data.event);
  const std::vector<double> times{6, 7, 10, 13, 16, 22, 23};
  const std::vector<long long> at_risk{21, 17, 15, 12, 11, 7, 6};
  const std::vector<double> survival{18.0 / 21, 0.806723, 0.752941, 0.690196,
                                     0.627451,  0.537815, 0.448179};
  const std::vector<double> standard_error{0.0764, 0.0869, 0.0963, 0.1068, 0.1141, 0.1282, 0.1346};
  REQUIRE(curve.steps.size() == times.size());
  CHECK(curve.subjects == 21);
  CHECK(curve.events == 9);
  for (std::size_t j = 0; j < times.size(); ++j) {
    INFO("t = " << times[j]);
    CHECK(curve.steps[j].time == times[j]);
    CHECK(curve.steps[j].at_risk == at_risk[j]);
    CHECK(curve.steps[j].survival == Approx(survival[j]).margin(5e-7));
    // The table's SE are rounded to 4 decimals.
    CHECK(std::sqrt(curve.steps[j].greenwood_variance) == Approx(standard_error[j]).margin(5e-5));
  }
  CHECK(curve.steps[0].events == 3);
  CHECK(curve.steps[0].lower == Approx(0.6197).margin(1e-4));
  CHECK(curve.steps[0].upper == Approx(0.9516).margin(1e-4));
  CHECK(curve.steps[6].lower == Approx(0.1881).margin(1e-4));
  CHECK(curve.steps[6].upper == Approx(0.6801).margin(1e-4));
}

TEST_CASE("Kaplan-Meier median and its interval for the 6-MP data", "[report]") {
  const Remission data;
  const KaplanMeierCurve curve = kaplan_meier(data.time, data.event);
  REQUIRE(curve.median);
  CHECK(*curve.median == 23.0);
  REQUIRE(curve.median_lower);
  CHECK(*curve.median_lower == 13.0);
  CHECK_FALSE(curve.median_upper);
}

TEST_CASE("Kaplan-Meier survival_at is a right-continuous step function", "[report]") {
  const Remission data;
  const KaplanMeierCurve curve = kaplan_meier(data.time, data.event);
  CHECK(survival_at(curve, 5.9).survival == 1.0);
  CHECK(survival_at(curve, 5.9).at_risk == 21);
  CHECK(survival_at(curve, 6.0).survival == Approx(18.0 / 21));
  CHECK(survival_at(curve, 12.9).survival == Approx(0.752941).margin(5e-7));
  CHECK(survival_at(curve, 100.0).survival == Approx(0.448179).margin(5e-7));
}

TEST_CASE("Kaplan-Meier without events stays at 1, with all events it reaches 0", "[report]") {
  const KaplanMeierCurve held = kaplan_meier({10, 10, 10}, {false, false, false});
  CHECK(held.steps.empty());
  CHECK_FALSE(held.median);
  CHECK(survival_at(held, 10).survival == 1.0);
  // Times 1, 2, 3, all events: S = 2/3, 1/3, 0; the median is 2 (S(2) = 1/3 <= 0.5).
  const KaplanMeierCurve lost = kaplan_meier({3, 1, 2}, {true, true, true});
  REQUIRE(lost.steps.size() == 3);
  CHECK(lost.steps[0].survival == Approx(2.0 / 3));
  CHECK(lost.steps[2].survival == 0.0);
  CHECK(lost.steps[2].lower == 0.0);
  CHECK(lost.steps[2].upper == 0.0);
  REQUIRE(lost.median);
  CHECK(*lost.median == 2.0);
}

// x = 1 2 2 3 4 4 and y = 0 1 0 1 1 1 (a binary outcome, as held is).
// Average ranks: x -> 1 2.5 2.5 4 5.5 5.5; y -> 1.5 4.5 1.5 4.5 4.5 4.5 (two zeros share
// ranks 1 and 2, four ones share 3 to 6). Both mean 3.5; deviations
// dx = -2.5 -1 -1 0.5 2 2, dy = -2 1 -2 1 1 1: sum dx dy = 10.5, sum dx^2 = 16.5,
// sum dy^2 = 12, rho = 10.5 / sqrt(198) = 0.746203. Fisher z: atanh(rho) -+ 1.96 * 1.06 /
// sqrt(3) gives [-0.230909, 0.973946].
TEST_CASE("Spearman's rho with ties uses average ranks", "[report]") {
  const std::vector<double> x{1, 2, 2, 3, 4, 4};
  const std::vector<double> y{0, 1, 0, 1, 1, 1};
  const std::vector<double> ranks = average_ranks(x);
  CHECK(ranks == std::vector<double>{1, 2.5, 2.5, 4, 5.5, 5.5});
  CHECK(average_ranks(y) == std::vector<double>{1.5, 4.5, 1.5, 4.5, 4.5, 4.5});
  const RankCorrelation rho = spearman_correlation(x, y);
  CHECK(rho.n == 6);
  CHECK(rho.rho == Approx(10.5 / std::sqrt(198.0)).epsilon(1e-12));
  CHECK(rho.low == Approx(-0.230909).margin(1e-6));
  CHECK(rho.high == Approx(0.973946).margin(1e-6));
}

TEST_CASE("Spearman's rho is invariant to monotone maps and undefined for constants", "[report]") {
  const std::vector<double> x{0.1, 0.5, 0.2, 0.9, 0.7};
  std::vector<double> cubed;
  for (double v : x)
    cubed.push_back(-v * v * v);  // strictly decreasing: rho = -1
  const RankCorrelation perfect = spearman_correlation(x, cubed);
  CHECK(perfect.rho == Approx(-1.0));
  CHECK(perfect.low == Approx(-1.0));
  CHECK(std::isnan(spearman_correlation(x, {1, 1, 1, 1, 1}).rho));
  CHECK(std::isnan(spearman_correlation({1, 2, 3}, {1, 2, 3}).low));  // n <= 3: no interval
}

// Wilson 95% by hand, z = 1.959964: for k of n, centre (p + z^2 / 2n) / (1 + z^2 / n) and half
// width z sqrt(p (1 - p) / n + z^2 / 4n^2) / (1 + z^2 / n). 2 of 5: [0.117621, 0.769276];
// 3 of 5: [0.230724, 0.882379]; 0 of 5: [0, 0.434482]; 5 of 5: [0.565518, 1].
TEST_CASE("Quantile bins hold equal counts and Wilson intervals", "[report]") {
  std::vector<double> x;
  std::vector<bool> held;
  for (int i = 0; i < 20; ++i)
    x.push_back(19 - i);  // unsorted input: the bins sort it
  // Sorted by x, successes: 0-4 two of five, 5-9 three of five, 10-14 none, 15-19 all.
  const std::vector<bool> sorted_held{1, 1, 0, 0, 0, 1, 1, 1, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 1};
  for (int i = 0; i < 20; ++i)
    held.push_back(sorted_held[19 - i]);
  const std::vector<ProportionBin> bins = quantile_bins(x, held, 4);
  REQUIRE(bins.size() == 4);
  CHECK(bins[0].n == 5);
  CHECK(bins[0].low == 0.0);
  CHECK(bins[0].high == 4.0);
  CHECK(bins[0].mean == 2.0);
  CHECK(bins[0].successes == 2);
  CHECK(bins[0].fraction.low == Approx(0.117621).margin(1e-6));
  CHECK(bins[0].fraction.high == Approx(0.769276).margin(1e-6));
  CHECK(bins[1].fraction.low == Approx(0.230724).margin(1e-6));
  CHECK(bins[1].fraction.high == Approx(0.882379).margin(1e-6));
  CHECK(bins[2].successes == 0);
  CHECK(bins[2].fraction.low == 0.0);
  CHECK(bins[2].fraction.high == Approx(0.434482).margin(1e-6));
  CHECK(bins[3].fraction.low == Approx(0.565518).margin(1e-6));
  CHECK(bins[3].fraction.high == 1.0);
}

TEST_CASE("Quantile bins never split a run of equal values", "[report]") {
  // Five bins asked of 1 1 1 1 2 2 3 3 3 3: the first quantile cut (after 2 values) moves past
  // the run of 1s, the second (after 5) past the 2s, the third (after 7) to the end.
  const std::vector<double> x{3, 1, 2, 3, 1, 1, 3, 2, 1, 3};
  const std::vector<bool> held(10, true);
  const std::vector<ProportionBin> bins = quantile_bins(x, held, 5);
  REQUIRE(bins.size() == 3);
  CHECK(bins[0].n == 4);
  CHECK(bins[0].low == 1.0);
  CHECK(bins[0].high == 1.0);
  CHECK(bins[1].n == 2);
  CHECK(bins[1].mean == 2.0);
  CHECK(bins[2].n == 4);
  CHECK(bins[2].fraction.high == 1.0);
}

// Closed forms of the chi-square tail: Q = erfc(sqrt(x / 2)) for 1 degree of freedom and
// exp(-x / 2) sum_{k < dof/2} (x / 2)^k / k! for even dof; and the tabulated 5 % point of 9
// degrees of freedom, 16.918978.
TEST_CASE("The chi-square tail matches its closed forms", "[report]") {
  CHECK(chi_square_survival(3.841458820694124, 1) == Approx(0.05).epsilon(1e-12));
  CHECK(chi_square_survival(100.0, 1) == Approx(std::erfc(std::sqrt(50.0))).epsilon(1e-10));
  CHECK(chi_square_survival(5.0, 2) == Approx(std::exp(-2.5)).epsilon(1e-12));
  CHECK(chi_square_survival(50.0, 4) == Approx(std::exp(-25.0) * 26.0).epsilon(1e-10));
  CHECK(chi_square_survival(16.918977604620448, 9) == Approx(0.05).epsilon(1e-9));
  CHECK(chi_square_survival(0.0, 3) == 1.0);
}

TEST_CASE("The chi-square tail outside its domain", "[report]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  CHECK(std::isnan(chi_square_survival(1.0, 0)));
  CHECK(std::isnan(chi_square_survival(1.0, -2)));
  CHECK(std::isnan(chi_square_survival(nan, 3)));
  CHECK(std::isnan(chi_square_survival(-1.0, 0)));  // the degrees of freedom are checked first
  CHECK(chi_square_survival(-4.0, 3) == 1.0);
  CHECK(chi_square_survival(-inf, 3) == 1.0);
  CHECK(chi_square_survival(inf, 3) == 0.0);
  CHECK(chi_square_survival(2000.0, 1) == 0.0);  // below the smallest double
}

// The 97.5 % normal quantile the intervals default to, against Boost.Math's.
TEST_CASE("The default z is the 97.5 % normal quantile", "[report]") {
  const double z = boost::math::quantile(boost::math::normal(), 0.975);
  CHECK(kZ95 == Approx(z).epsilon(1e-15));
}

// Two bins: 6 of 10 held and 2 of 10. Pooled p = 0.4, so the expected held counts are 4 and 4,
// the expected lost 6 and 6: X^2 = 2^2/4 + 2^2/6 + 2^2/4 + 2^2/6 = 10/3 on 1 degree of freedom,
// p = erfc(sqrt(5/3)), Cramer's V = sqrt((10/3) / 20) = 0.408248.
TEST_CASE("Chi-square homogeneity of the hold probability across bins", "[report]") {
  std::vector<ProportionBin> bins(2);
  bins[0].n = 10;
  bins[0].successes = 6;
  bins[1].n = 10;
  bins[1].successes = 2;
  const Homogeneity h = bin_homogeneity(bins);
  CHECK(h.dof == 1);
  CHECK(h.statistic == Approx(10.0 / 3.0).epsilon(1e-12));
  CHECK(h.p_value == Approx(std::erfc(std::sqrt(5.0 / 3.0))).epsilon(1e-10));
  CHECK(h.cramers_v == Approx(0.408248).margin(1e-6));
  bins[1].successes = 10;
  bins[0].successes = 10;
  CHECK(std::isnan(bin_homogeneity(bins).p_value));  // every sample held: nothing to test
}

}  // namespace
}  // namespace eglider
