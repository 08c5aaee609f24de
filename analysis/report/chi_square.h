#pragma once
// Pearson's chi-square test of homogeneity for the hold probability across bins of a parameter:
// it sees any dependence, also the non-monotone one (hold best near the nominal value) that a
// rank correlation averages away.
#include <vector>

#include "analysis/report/proportion_bins.h"

namespace eglider {

// P(X > x) for X chi-square with `dof` degrees of freedom: the regularised upper incomplete
// gamma function Q(dof / 2, x / 2), from Boost.Math (boost::math::gamma_q), accurate to a few
// ulp. NaN for dof < 1 or a NaN x; 1 for x <= 0; 0 for x = +infinity.
double chi_square_survival(double x, int dof);

struct Homogeneity {
  double statistic = 0.0;  // X^2 = sum over bins and {held, not held} of (O - E)^2 / E
  int dof = 0;             // bins - 1
  double p_value = 0.0;
  double cramers_v = 0.0;  // sqrt(X^2 / n): 0 no dependence, 1 the bin decides the outcome
};

// NaN fields when it is undefined: fewer than two bins, or every sample held (or none).
Homogeneity bin_homogeneity(const std::vector<ProportionBin>& bins);

}  // namespace eglider
