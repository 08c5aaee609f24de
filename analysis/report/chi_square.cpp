#include "analysis/report/chi_square.h"

#include <cmath>
#include <limits>

namespace eglider {
namespace {

constexpr double kEpsilon = 1e-15;
constexpr int kMaxIterations = 100000;

// P(a, x) by its series, for x < a + 1.
double lower_series(double a, double x) {
  double term = 1.0 / a;
  double sum = term;
  for (int n = 1; n < kMaxIterations; ++n) {
    term *= x / (a + n);
    sum += term;
    if (std::fabs(term) < std::fabs(sum) * kEpsilon)
      break;
  }
  return sum * std::exp(-x + a * std::log(x) - std::lgamma(a));
}

// Q(a, x) by Lentz's continued fraction, for x >= a + 1.
double upper_fraction(double a, double x) {
  const double tiny = std::numeric_limits<double>::min() / kEpsilon;
  double b = x + 1.0 - a;
  double c = 1.0 / tiny;
  double d = 1.0 / b;
  double h = d;
  for (int i = 1; i < kMaxIterations; ++i) {
    const double an = -i * (i - a);
    b += 2.0;
    d = an * d + b;
    d = std::fabs(d) < tiny ? tiny : d;
    c = b + an / c;
    c = std::fabs(c) < tiny ? tiny : c;
    d = 1.0 / d;
    const double delta = d * c;
    h *= delta;
    if (std::fabs(delta - 1.0) < kEpsilon)
      break;
  }
  return std::exp(-x + a * std::log(x) - std::lgamma(a)) * h;
}

}  // namespace

double chi_square_survival(double x, int dof) {
  if (dof < 1 || std::isnan(x))
    return std::numeric_limits<double>::quiet_NaN();
  if (x <= 0.0)
    return 1.0;
  const double a = 0.5 * dof;
  const double half = 0.5 * x;
  return half < a + 1.0 ? 1.0 - lower_series(a, half) : upper_fraction(a, half);
}

Homogeneity bin_homogeneity(const std::vector<ProportionBin>& bins) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  long long n = 0, successes = 0;
  for (const ProportionBin& b : bins) {
    n += b.n;
    successes += b.successes;
  }
  Homogeneity h;
  h.dof = static_cast<int>(bins.size()) - 1;
  if (h.dof < 1 || successes == 0 || successes == n) {
    h.statistic = h.p_value = h.cramers_v = nan;
    return h;
  }
  const double p = static_cast<double>(successes) / static_cast<double>(n);
  for (const ProportionBin& b : bins) {
    const double expected_held = static_cast<double>(b.n) * p;
    const double expected_lost = static_cast<double>(b.n) * (1.0 - p);
    const double held = static_cast<double>(b.successes);
    const double lost = static_cast<double>(b.n - b.successes);
    h.statistic += (held - expected_held) * (held - expected_held) / expected_held +
                   (lost - expected_lost) * (lost - expected_lost) / expected_lost;
  }
  h.p_value = chi_square_survival(h.statistic, h.dof);
  h.cramers_v = std::sqrt(h.statistic / static_cast<double>(n));
  return h;
}

}  // namespace eglider
