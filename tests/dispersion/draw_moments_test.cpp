// The distributions' moments against closed forms. N = 2e5 samples per case; a moment passes
// within 4 standard errors (a false alarm about once in 16000 checks, and the draws are fixed
// by the seed, so a pass is reproducible). Standard errors: sigma / sqrt(N) for a mean,
// sqrt((m4 - s^4) / N) for a variance (m4 the sample's fourth central moment), and
// sqrt((S_ii S_jj + S_ij^2) / N) for a Gaussian covariance entry.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "kernels/dispersion/draw_sample.h"

namespace eglider {
namespace {

constexpr long long kSamples = 200000;
constexpr double kStandardErrors = 4.0;
constexpr double kPi = 3.14159265358979323846;

DispersionPlan single_entry_plan(const DispersionEntry& entry, long long samples,
                                 unsigned long long seed = 2024) {
  DispersionPlan plan{};
  plan.seed = seed;
  plan.sample_count = samples;
  plan.entry_count = 1;
  plan.entries[0] = entry;
  return plan;
}

DispersionEntry scalar_entry(DistributionKind kind, DispersionTargetId target) {
  DispersionEntry entry{};
  entry.target = target;
  entry.kind = kind;
  entry.dimension = 1;
  return entry;
}

// Component `c` of target `t` for samples [0, n).
std::vector<double> draw_component(const DispersionPlan& plan, DispersionTargetId t, int c,
                                   long long n) {
  std::vector<double> values(static_cast<std::size_t>(n));
  SampleDraws draws;
  for (long long i = 0; i < n; ++i) {
    draw_sample(plan, i, &draws);
    values[static_cast<std::size_t>(i)] = draws.value[static_cast<int>(t)][c];
  }
  return values;
}

struct Moments {
  double mean;
  double variance;  // with N - 1
  double m4;        // fourth central moment
  double n;
};

Moments moments(const std::vector<double>& x) {
  Moments m{0.0, 0.0, 0.0, static_cast<double>(x.size())};
  for (double v : x)
    m.mean += v;
  m.mean /= m.n;
  for (double v : x) {
    const double d = (v - m.mean) * (v - m.mean);
    m.variance += d;
    m.m4 += d * d;
  }
  m.variance /= m.n - 1.0;
  m.m4 /= m.n;
  return m;
}

void check_mean_and_variance(const std::vector<double>& x, double mean, double variance) {
  const Moments m = moments(x);
  const double mean_se = std::sqrt(variance / m.n);
  const double variance_se = std::sqrt((m.m4 - m.variance * m.variance) / m.n);
  INFO("mean " << m.mean << " vs " << mean << " (se " << mean_se << "), variance " << m.variance
               << " vs " << variance << " (se " << variance_se << ")");
  CHECK(std::fabs(m.mean - mean) < kStandardErrors * mean_se);
  CHECK(std::fabs(m.variance - variance) < kStandardErrors * variance_se);
}

double pdf(double x) {
  return std::exp(-0.5 * x * x) / std::sqrt(2.0 * kPi);
}
double cdf(double x) {
  return 0.5 * std::erfc(-x / std::sqrt(2.0));
}

TEST_CASE("normal draws have the requested mean and sigma", "[dispersion]") {
  DispersionEntry entry = scalar_entry(DistributionKind::kNormal, DispersionTargetId::kMass);
  entry.mean[0] = 1.33;
  entry.sigma[0] = 0.02;
  const DispersionPlan plan = single_entry_plan(entry, kSamples);
  check_mean_and_variance(draw_component(plan, entry.target, 0, kSamples), 1.33, 0.02 * 0.02);
}

TEST_CASE("vector normal draws use each component's sigma", "[dispersion]") {
  DispersionEntry entry{};
  entry.target = DispersionTargetId::kInitialPosition;
  entry.kind = DistributionKind::kNormal;
  entry.dimension = 3;
  const double mean[3] = {177.453, -2.0, 0.5};
  const double sigma[3] = {0.1, 0.1, 0.05};
  for (int c = 0; c < 3; ++c) {
    entry.mean[c] = mean[c];
    entry.sigma[c] = sigma[c];
  }
  const DispersionPlan plan = single_entry_plan(entry, kSamples);
  for (int c = 0; c < 3; ++c) {
    INFO("component " << c);
    check_mean_and_variance(draw_component(plan, entry.target, c, kSamples), mean[c],
                            sigma[c] * sigma[c]);
  }
}

// Sample covariance of the three components against `s`, and the draws' largest offset along
// `null_direction` (pass zeros when s is regular).
void check_covariance(const double (&l)[3][3], const double (&s)[3][3],
                      const double (&null_direction)[3], double* worst_null_offset) {
  DispersionEntry entry{};
  entry.target = DispersionTargetId::kInitialVelocity;
  entry.kind = DistributionKind::kNormal;
  entry.dimension = 3;
  entry.has_covariance = true;
  const double mean[3] = {1e-3, -2e-3, 0.0};
  for (int i = 0; i < 3; ++i) {
    entry.mean[i] = mean[i];
    for (int j = 0; j < 3; ++j)
      entry.cholesky[i][j] = l[i][j];
  }
  const DispersionPlan plan = single_entry_plan(entry, kSamples);
  std::vector<double> x[3];
  for (int c = 0; c < 3; ++c)
    x[c] = draw_component(plan, entry.target, c, kSamples);
  const double n = static_cast<double>(kSamples);
  *worst_null_offset = 0.0;
  for (long long k = 0; k < kSamples; ++k) {
    double offset = 0.0;
    for (int c = 0; c < 3; ++c)
      offset += null_direction[c] * (x[c][k] - mean[c]);
    *worst_null_offset = std::max(*worst_null_offset, std::fabs(offset));
  }
  for (int i = 0; i < 3; ++i) {
    const Moments m = moments(x[i]);
    CHECK(std::fabs(m.mean - mean[i]) < kStandardErrors * std::sqrt(s[i][i] / n));
    for (int j = 0; j <= i; ++j) {
      const double mean_j = moments(x[j]).mean;
      double sum = 0.0;
      for (long long k = 0; k < kSamples; ++k)
        sum += (x[i][k] - m.mean) * (x[j][k] - mean_j);
      const double cov = sum / (n - 1.0);
      const double se = std::sqrt((s[i][i] * s[j][j] + s[i][j] * s[i][j]) / n);
      INFO("covariance (" << i << ", " << j << ") = " << cov << " vs " << s[i][j] << " (se " << se
                          << ")");
      CHECK(std::fabs(cov - s[i][j]) <= kStandardErrors * se);
    }
  }
}

TEST_CASE("covariance draws reproduce the covariance matrix", "[dispersion]") {
  // S = L L^T for a regular lower-triangular L (m/s).
  const double l[3][3] = {{2e-5, 0.0, 0.0}, {-1e-5, 1.5e-5, 0.0}, {5e-6, 8e-6, 1e-5}};
  double s[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      s[i][j] = 0.0;
      for (int k = 0; k < 3; ++k)
        s[i][j] += l[i][k] * l[j][k];
    }
  double offset = 0.0;
  check_covariance(l, s, {0.0, 0.0, 0.0}, &offset);
}

TEST_CASE("a singular covariance is drawn on its plane", "[dispersion]") {
  // Rank 2: z = x + y exactly (the factor semidefinite_cholesky gives for this matrix, whose
  // third pivot is zero), so every draw satisfies x + y - z = 0 to rounding.
  const double a = 2e-5, b = 1e-5;
  const double s[3][3] = {{a * a, 0.0, a * a}, {0.0, b * b, b * b}, {a * a, b * b, a * a + b * b}};
  const double l[3][3] = {{a, 0.0, 0.0}, {0.0, b, 0.0}, {a, b, 0.0}};
  double offset = 0.0;
  check_covariance(l, s, {1.0, 1.0, -1.0}, &offset);
  CHECK(offset < 1e-18);  // rounding of values near 1e-4 m/s
}

TEST_CASE("uniform draws have the uniform's mean and variance", "[dispersion]") {
  DispersionEntry entry =
      scalar_entry(DistributionKind::kUniform, DispersionTargetId::kChargeToMass);
  entry.low[0] = -1.2e-5;
  entry.high[0] = -0.8e-5;
  const DispersionPlan plan = single_entry_plan(entry, kSamples);
  const std::vector<double> x = draw_component(plan, entry.target, 0, kSamples);
  for (double v : x) {
    REQUIRE(v >= -1.2e-5);
    REQUIRE(v <= -0.8e-5);
  }
  const double width = 0.4e-5;
  check_mean_and_variance(x, -1.0e-5, width * width / 12.0);
}

TEST_CASE("lognormal draws have the requested mean and sigma of ln X", "[dispersion]") {
  DispersionEntry entry = scalar_entry(DistributionKind::kLognormal, DispersionTargetId::kRadius);
  entry.mean[0] = std::log(0.065);
  entry.sigma[0] = 0.3;
  const DispersionPlan plan = single_entry_plan(entry, kSamples);
  std::vector<double> x = draw_component(plan, entry.target, 0, kSamples);
  for (double& v : x) {
    REQUIRE(v > 0.0);
    v = std::log(v);
  }
  check_mean_and_variance(x, std::log(0.065), 0.09);
}

// Truncated N(mu, sigma^2) on [low, high]: every draw inside, and the closed-form moments
//   mean = mu + sigma (phi(a) - phi(b)) / Z,
//   var = sigma^2 (1 + (a phi(a) - b phi(b)) / Z - ((phi(a) - phi(b)) / Z)^2),
// a, b the standardised bounds, Z = Phi(b) - Phi(a) (from std::erfc, independent of the code).
void check_truncated(double mu, double sigma, double low, double high) {
  DispersionEntry entry =
      scalar_entry(DistributionKind::kTruncatedNormal, DispersionTargetId::kFieldScale);
  entry.mean[0] = mu;
  entry.sigma[0] = sigma;
  entry.low[0] = low;
  entry.high[0] = high;
  const DispersionPlan plan = single_entry_plan(entry, kSamples);
  const std::vector<double> x = draw_component(plan, entry.target, 0, kSamples);
  for (double v : x) {
    REQUIRE(v >= low);
    REQUIRE(v <= high);
  }
  const double a = (low - mu) / sigma, b = (high - mu) / sigma;
  // The upper-tail form of Z for bounds above the mean, where Phi(b) - Phi(a) would cancel.
  const double z = a > 0.0 ? 0.5 * (std::erfc(a / std::sqrt(2.0)) - std::erfc(b / std::sqrt(2.0)))
                           : cdf(b) - cdf(a);
  const double shift = (pdf(a) - pdf(b)) / z;
  const double mean = mu + sigma * shift;
  const double variance = sigma * sigma * (1.0 + (a * pdf(a) - b * pdf(b)) / z - shift * shift);
  INFO("truncated to [" << low << ", " << high << "]");
  check_mean_and_variance(x, mean, variance);
}

TEST_CASE("truncated normal draws stay inside the bounds and match the truncated moments",
          "[dispersion]") {
  SECTION("two-sided, asymmetric") {
    check_truncated(1.0, 0.2, 0.8, 1.4);
  }
  SECTION("one-sided far upper tail, low = mu + 3 sigma") {
    check_truncated(1.0, 0.2, 1.6, 3.0);
  }
  SECTION("far upper tail, low = mu + 8 sigma") {
    check_truncated(0.0, 1.0, 8.0, 9.0);
  }
  SECTION("far lower tail, high = mu - 5 sigma") {
    check_truncated(10.0, 2.0, -30.0, 0.0);
  }
}

TEST_CASE("list draws pick each value equally often", "[dispersion]") {
  SECTION("scalar") {
    DispersionPlan plan{};
    plan.seed = 5;
    plan.entry_count = 1;
    DispersionEntry& entry = plan.entries[0];
    entry = scalar_entry(DistributionKind::kList, DispersionTargetId::kCharge);
    const double values[] = {-3e-7, -2e-7, -1e-7, 0.0, 1e-7};
    entry.list_count = 5;
    entry.list_offset = 7;  // not at the start: offsets must be honoured
    for (int i = 0; i < 5; ++i)
      plan.list_values[7 + i] = values[i];
    std::vector<double> counts(5, 0.0);
    SampleDraws draws;
    for (long long i = 0; i < kSamples; ++i) {
      draw_sample(plan, i, &draws);
      const double v = draws.value[static_cast<int>(DispersionTargetId::kCharge)][0];
      int found = -1;
      for (int k = 0; k < 5; ++k)
        if (v == values[k])
          found = k;
      REQUIRE(found >= 0);
      counts[static_cast<std::size_t>(found)] += 1.0;
    }
    const double p = 0.2, n = static_cast<double>(kSamples);
    for (double c : counts)
      CHECK(std::fabs(c - n * p) < kStandardErrors * std::sqrt(n * p * (1 - p)));
  }
  SECTION("vectors are drawn whole") {
    DispersionPlan plan{};
    plan.seed = 6;
    plan.entry_count = 1;
    DispersionEntry& entry = plan.entries[0];
    entry.target = DispersionTargetId::kInitialVelocity;
    entry.kind = DistributionKind::kList;
    entry.dimension = 3;
    entry.list_count = 3;
    const double values[9] = {0, 0, 0, 1e-3, 2e-3, 3e-3, -1e-3, 5e-4, 7e-4};
    for (int i = 0; i < 9; ++i)
      plan.list_values[i] = values[i];
    std::vector<double> counts(3, 0.0);
    SampleDraws draws;
    for (long long i = 0; i < kSamples; ++i) {
      draw_sample(plan, i, &draws);
      const double* v = draws.value[static_cast<int>(DispersionTargetId::kInitialVelocity)];
      int found = -1;
      for (int k = 0; k < 3; ++k)
        if (v[0] == values[3 * k] && v[1] == values[3 * k + 1] && v[2] == values[3 * k + 2])
          found = k;
      REQUIRE(found >= 0);
      counts[static_cast<std::size_t>(found)] += 1.0;
    }
    const double p = 1.0 / 3.0, n = static_cast<double>(kSamples);
    for (double c : counts)
      CHECK(std::fabs(c - n * p) < kStandardErrors * std::sqrt(n * p * (1 - p)));
  }
}

}  // namespace
}  // namespace eglider
