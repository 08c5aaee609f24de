#include "analysis/report/chi_square.h"

#include <cmath>
#include <limits>

#include <boost/math/policies/policy.hpp>
#include <boost/math/special_functions/gamma.hpp>

namespace eglider {
namespace {

// The arguments are checked before Boost sees them. Should Boost still meet a domain, pole,
// overflow or evaluation error, it sets errno and returns a value (NaN for a domain error, its
// best estimate where a series did not converge) instead of throwing: a report never fails on
// a p-value.
using QuietPolicy = boost::math::policies::policy<
    boost::math::policies::domain_error<boost::math::policies::errno_on_error>,
    boost::math::policies::pole_error<boost::math::policies::errno_on_error>,
    boost::math::policies::overflow_error<boost::math::policies::errno_on_error>,
    boost::math::policies::evaluation_error<boost::math::policies::errno_on_error>>;

}  // namespace

double chi_square_survival(double x, int dof) {
  if (dof < 1 || std::isnan(x))
    return std::numeric_limits<double>::quiet_NaN();
  if (x <= 0.0)
    return 1.0;
  if (std::isinf(x))
    return 0.0;
  return boost::math::gamma_q(0.5 * dof, 0.5 * x, QuietPolicy());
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
