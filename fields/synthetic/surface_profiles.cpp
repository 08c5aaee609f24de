#include "fields/synthetic/surface_profiles.h"

#include <cmath>

namespace eglider {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct QuadratureRule {
  std::vector<double> nodes, weights;
};

// Newton on P_n from the usual asymptotic guesses; converges to rounding for any n used here.
QuadratureRule gauss_legendre(int n) {
  QuadratureRule rule{std::vector<double>(n), std::vector<double>(n)};
  for (int i = 0; i < (n + 1) / 2; ++i) {
    double x = std::cos(kPi * (i + 0.75) / (n + 0.5));
    double dp = 1.0;
    for (int iteration = 0; iteration < 100; ++iteration) {
      double p0 = 1.0, p1 = x;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = n * (x * p1 - p0) / (x * x - 1.0);
      const double step = p1 / dp;
      x -= step;
      if (std::fabs(step) <= 1e-15)
        break;
    }
    const double w = 2.0 / ((1.0 - x * x) * dp * dp);
    rule.nodes[i] = x;
    rule.nodes[n - 1 - i] = -x;
    rule.weights[i] = rule.weights[n - 1 - i] = w;
  }
  return rule;
}

}  // namespace

std::vector<double> two_term_coefficients(double day_V, double night_V) {
  return {0.5 * (day_V + night_V), 0.5 * (day_V - night_V)};
}

std::vector<double> step_coefficients(double day_V, double night_V, int l_max) {
  // P_l(0) by the three-term recurrence at mu = 0: P_{l+1}(0) = -l/(l+1) P_{l-1}(0).
  std::vector<double> p0(l_max + 2, 0.0);
  p0[0] = 1.0;
  for (int l = 1; l + 1 <= l_max + 1; ++l)
    p0[l + 1] = -static_cast<double>(l) / (l + 1) * p0[l - 1];
  std::vector<double> a(l_max + 1, 0.0);
  a[0] = 0.5 * (day_V + night_V);
  for (int l = 1; l <= l_max; l += 2)
    a[l] = 0.5 * (day_V - night_V) * (p0[l - 1] - p0[l + 1]);
  return a;
}

double tanh_profile(double mu, double day_V, double night_V, double width_mu) {
  return 0.5 * (day_V + night_V) +
         0.5 * (day_V - night_V) * std::tanh(mu / width_mu) / std::tanh(1.0 / width_mu);
}

std::vector<double> tanh_coefficients(double day_V, double night_V, double width_mu, int l_max) {
  // The profile is analytic within |Im mu| < pi w / 2, so the quadrature error falls like
  // exp(-pi w n); 20/w nodes beyond the polynomial degree leave it far below rounding.
  const int n = 2 * (l_max + 1) + static_cast<int>(std::ceil(20.0 / width_mu));
  const QuadratureRule rule = gauss_legendre(n);
  std::vector<double> a(l_max + 1, 0.0);
  for (int q = 0; q < n; ++q) {
    const double mu = rule.nodes[q];
    const double f = rule.weights[q] * tanh_profile(mu, day_V, night_V, width_mu);
    double p_previous = 1.0, p = mu;
    a[0] += 0.5 * f;
    for (int l = 1; l <= l_max; ++l) {
      a[l] += 0.5 * (2 * l + 1) * f * p;
      const double p_next = ((2.0 * l + 1.0) * mu * p - l * p_previous) / (l + 1.0);
      p_previous = p;
      p = p_next;
    }
  }
  // P_l(1) = 1 and P_l(-1) = (-1)^l: the truncated series at the poles.
  double at_day = 0.0, at_night = 0.0;
  for (int l = 0; l <= l_max; ++l) {
    at_day += a[l];
    at_night += (l % 2 == 0) ? a[l] : -a[l];
  }
  const double miss_day = day_V - at_day, miss_night = night_V - at_night;
  a[0] += 0.5 * (miss_day + miss_night);
  a[1] += 0.5 * (miss_day - miss_night);
  return a;
}

}  // namespace eglider
