#include "analysis/report/rank_correlation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace eglider {

std::vector<double> average_ranks(const std::vector<double>& values) {
  std::vector<std::size_t> order(values.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return values[a] < values[b]; });
  std::vector<double> ranks(values.size());
  for (std::size_t first = 0; first < order.size();) {
    std::size_t last = first;
    while (last + 1 < order.size() && values[order[last + 1]] == values[order[first]])
      ++last;
    // Positions first..last hold ranks first+1..last+1; each gets their mean.
    const double rank = 0.5 * static_cast<double>(first + last) + 1.0;
    for (std::size_t k = first; k <= last; ++k)
      ranks[order[k]] = rank;
    first = last + 1;
  }
  return ranks;
}

double pearson_correlation(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() != y.size())
    throw std::invalid_argument("pearson_correlation: series differ in length");
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (x.size() < 2)
    return nan;
  const double n = static_cast<double>(x.size());
  const double mean_x = std::accumulate(x.begin(), x.end(), 0.0) / n;
  const double mean_y = std::accumulate(y.begin(), y.end(), 0.0) / n;
  double sxx = 0.0, syy = 0.0, sxy = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double dx = x[i] - mean_x;
    const double dy = y[i] - mean_y;
    sxx += dx * dx;
    syy += dy * dy;
    sxy += dx * dy;
  }
  if (sxx <= 0.0 || syy <= 0.0)
    return nan;
  return std::clamp(sxy / std::sqrt(sxx * syy), -1.0, 1.0);
}

RankCorrelation spearman_correlation(const std::vector<double>& x, const std::vector<double>& y,
                                     double z) {
  RankCorrelation out;
  out.n = static_cast<long long>(x.size());
  out.rho = pearson_correlation(average_ranks(x), average_ranks(y));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (std::isnan(out.rho) || out.n <= 3) {
    out.low = out.high = nan;
    return out;
  }
  const double standard_error = 1.06 / std::sqrt(static_cast<double>(out.n - 3));
  const double fisher = std::atanh(out.rho);  // infinite at |rho| = 1: the interval is the point
  out.low = std::tanh(fisher - z * standard_error);
  out.high = std::tanh(fisher + z * standard_error);
  return out;
}

}  // namespace eglider
