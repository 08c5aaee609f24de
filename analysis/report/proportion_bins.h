#pragma once
// A success fraction in bins of a covariate: the hold probability against a dispersed parameter,
// each bin with its 95% Wilson interval.
#include <vector>

#include "host/engine/outcome_statistics.h"

namespace eglider {

struct ProportionBin {
  double low = 0.0;   // smallest covariate value in the bin
  double high = 0.0;  // largest
  double mean = 0.0;  // mean covariate value: where the bin is plotted
  long long n = 0;
  long long successes = 0;
  ProportionInterval fraction{0.0, 0.0, 0.0};  // Wilson, 95%
};

// The 95% Wilson interval of k successes in n, with its ends pinned to exactly 0 at k = 0 and 1
// at k = n (where the closed form leaves rounding residue such as 1e-19).
ProportionInterval wilson_95(long long k, long long n);

// Up to `bins` bins of (nearly) equal counts over the sorted covariate, which must be finite (a
// NaN has no place in the order; the caller counts and leaves it out) (quantile bins). A run of
// equal values is never split between bins, so discrete covariates (list draws) get one bin per
// value at most and bins can hold more than n / bins. Empty input: no bins.
std::vector<ProportionBin> quantile_bins(const std::vector<double>& covariate,
                                         const std::vector<bool>& success, int bins);

}  // namespace eglider
