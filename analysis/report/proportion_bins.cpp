#include "analysis/report/proportion_bins.h"

#include <algorithm>
#include <numeric>
#include <stdexcept>

namespace eglider {

ProportionInterval wilson_95(long long k, long long n) {
  ProportionInterval p = wilson_interval(k, n);
  if (k == 0)
    p.low = 0.0;
  if (k == n)
    p.high = 1.0;
  return p;
}

std::vector<ProportionBin> quantile_bins(const std::vector<double>& covariate,
                                         const std::vector<bool>& success, int bins) {
  if (covariate.size() != success.size())
    throw std::invalid_argument("quantile_bins: covariate and success differ in length");
  if (bins < 1)
    throw std::invalid_argument("quantile_bins: need at least one bin");
  std::vector<std::size_t> order(covariate.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return covariate[a] < covariate[b]; });

  std::vector<ProportionBin> out;
  const std::size_t n = order.size();
  std::size_t first = 0;
  for (int b = 1; b <= bins && first < n; ++b) {
    // The bin ends at the b-th quantile position, moved past any run of values equal to its
    // last one.
    std::size_t end =
        std::max(first + 1, (n * static_cast<std::size_t>(b)) / static_cast<std::size_t>(bins));
    while (end < n && covariate[order[end]] == covariate[order[end - 1]])
      ++end;
    ProportionBin bin;
    bin.low = covariate[order[first]];
    bin.high = covariate[order[end - 1]];
    double sum = 0.0;
    for (std::size_t k = first; k < end; ++k) {
      sum += covariate[order[k]];
      bin.successes += success[order[k]] ? 1 : 0;
    }
    bin.n = static_cast<long long>(end - first);
    bin.mean = sum / static_cast<double>(bin.n);
    bin.fraction = wilson_95(bin.successes, bin.n);
    out.push_back(bin);
    first = end;
  }
  return out;
}

}  // namespace eglider
