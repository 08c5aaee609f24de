#pragma once
// Spearman's rank correlation with ties (average ranks) and its confidence interval by Fisher's
// z transform with the Spearman standard error 1.06 / sqrt(n - 3) of Fieller, Hartley and
// Pearson (1957), which is what the report's driver ranking uses.
#include <vector>

namespace eglider {

// Ranks 1..n of finite values (the caller leaves out NaN and infinities); tied values share the
// mean of the ranks they span (1, 2.5, 2.5, 4 for 10, 20, 20, 30).
std::vector<double> average_ranks(const std::vector<double>& values);

// Pearson's correlation; NaN when either series is constant or shorter than 2.
double pearson_correlation(const std::vector<double>& x, const std::vector<double>& y);

struct RankCorrelation {
  long long n = 0;
  double rho = 0.0;  // NaN when undefined (a constant series)
  double low = 0.0;  // tanh(atanh(rho) -+ z 1.06 / sqrt(n - 3)); NaN for n <= 3
  double high = 0.0;
};

RankCorrelation spearman_correlation(const std::vector<double>& x, const std::vector<double>& y,
                                     double z = 1.959963984540054);

}  // namespace eglider
