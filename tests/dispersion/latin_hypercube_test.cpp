// Latin hypercube entries: one sample per stratum in every component, exactly; the marginals
// unchanged; and the variance reduction that is the point of stratifying.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include "kernels/dispersion/draw_sample.h"

namespace eglider {
namespace {

DispersionPlan lhs_plan(DispersionEntry entry, long long samples, unsigned long long seed) {
  DispersionPlan plan{};
  plan.seed = seed;
  plan.sample_count = samples;
  plan.entry_count = 1;
  entry.latin_hypercube = true;
  plan.entries[0] = entry;
  return plan;
}

// The stratum of u among n, decided exactly (the sign of fma(u, n, -k) is that of u n - k).
unsigned long long stratum_of(double u, unsigned long long n) {
  const double nd = static_cast<double>(n);
  unsigned long long k = static_cast<unsigned long long>(u * nd);
  if (k > 0 && std::fma(u, nd, -static_cast<double>(k)) < 0.0)
    --k;
  if (std::fma(u, nd, -static_cast<double>(k + 1)) >= 0.0)
    ++k;
  return k;
}

TEST_CASE("each LHS stratum of each component holds exactly one sample", "[dispersion]") {
  // U(0, 1) draws are the stratified uniforms themselves (0 + 1 u is exact).
  DispersionEntry entry{};
  entry.target = DispersionTargetId::kInitialPosition;
  entry.kind = DistributionKind::kUniform;
  entry.dimension = 3;
  for (int c = 0; c < 3; ++c)
    entry.high[c] = 1.0;
  for (long long n : {1ll, 2ll, 7ll, 1000ll, 4096ll, 10007ll}) {
    const DispersionPlan plan = lhs_plan(entry, n, 77);
    std::vector<int> hits[3];
    for (auto& h : hits)
      h.assign(static_cast<std::size_t>(n), 0);
    SampleDraws draws;
    for (long long i = 0; i < n; ++i) {
      draw_sample(plan, i, &draws);
      for (int c = 0; c < 3; ++c) {
        const double u = draws.value[static_cast<int>(entry.target)][c];
        REQUIRE(u > 0.0);
        REQUIRE(u < 1.0);
        ++hits[c][stratum_of(u, static_cast<unsigned long long>(n))];
      }
    }
    for (int c = 0; c < 3; ++c) {
      for (long long k = 0; k < n; ++k) {
        INFO("n = " << n << ", component " << c << ", stratum " << k);
        REQUIRE(hits[c][static_cast<std::size_t>(k)] == 1);
      }
    }
  }
}

TEST_CASE("components are stratified independently", "[dispersion]") {
  // Distinct permutations per component: the strata of x and y of one sample coincide for about
  // one sample in n, not for all.
  DispersionEntry entry{};
  entry.target = DispersionTargetId::kInitialVelocity;
  entry.kind = DistributionKind::kUniform;
  entry.dimension = 3;
  for (int c = 0; c < 3; ++c)
    entry.high[c] = 1.0;
  const long long n = 5000;
  const DispersionPlan plan = lhs_plan(entry, n, 78);
  int same = 0;
  SampleDraws draws;
  for (long long i = 0; i < n; ++i) {
    draw_sample(plan, i, &draws);
    const double* v = draws.value[static_cast<int>(entry.target)];
    same += stratum_of(v[0], n) == stratum_of(v[1], n);
  }
  CHECK(same < 20);
}

TEST_CASE("an LHS list with N a multiple of K picks each value exactly N / K times",
          "[dispersion]") {
  DispersionEntry entry{};
  entry.target = DispersionTargetId::kFieldScale;
  entry.kind = DistributionKind::kList;
  entry.dimension = 1;
  entry.list_count = 4;
  const long long n = 1000;
  DispersionPlan plan = lhs_plan(entry, n, 79);
  const double values[4] = {0.5, 1.0, 1.5, 2.0};
  for (int k = 0; k < 4; ++k)
    plan.list_values[k] = values[k];
  int counts[4] = {0, 0, 0, 0};
  SampleDraws draws;
  for (long long i = 0; i < n; ++i) {
    draw_sample(plan, i, &draws);
    for (int k = 0; k < 4; ++k)
      counts[k] += draws.value[static_cast<int>(entry.target)][0] == values[k];
  }
  for (int k = 0; k < 4; ++k)
    CHECK(counts[k] == 250);
}

TEST_CASE("LHS normal draws keep the normal marginal", "[dispersion]") {
  DispersionEntry entry{};
  entry.target = DispersionTargetId::kMass;
  entry.kind = DistributionKind::kNormal;
  entry.dimension = 1;
  entry.mean[0] = 2.0;
  entry.sigma[0] = 0.1;
  const long long n = 100000;
  const DispersionPlan plan = lhs_plan(entry, n, 80);
  // With one sample per 1/n of probability the empirical CDF is within 1/n of Phi everywhere:
  // the sorted draws' ranks must match their Phi to 1/n (plus rounding).
  std::vector<double> x(static_cast<std::size_t>(n));
  SampleDraws draws;
  for (long long i = 0; i < n; ++i) {
    draw_sample(plan, i, &draws);
    x[static_cast<std::size_t>(i)] = draws.value[static_cast<int>(entry.target)][0];
  }
  std::sort(x.begin(), x.end());
  double worst = 0.0;
  for (long long k = 0; k < n; ++k) {
    const double p =
        0.5 * std::erfc(-(x[static_cast<std::size_t>(k)] - 2.0) / 0.1 / std::sqrt(2.0));
    const double rank = static_cast<double>(k) / static_cast<double>(n);
    worst = std::max(worst, std::max(rank - p, p - rank - 1.0 / static_cast<double>(n)));
  }
  CHECK(worst < 1e-9);
}

TEST_CASE("LHS reduces the error of the sample mean far below plain Monte Carlo", "[dispersion]") {
  // 40 campaigns of N = 1000 N(0, 1) draws each: plain MC gives an RMS mean error near
  // 1/sqrt(N) (within [0.6, 1.5] of it: the chi-square(40) 1e-4 quantiles); LHS, one draw per
  // 1/N of probability, about 100 times less (measured 0.009 / sqrt(N)); 0.05 / sqrt(N) fails
  // for anything that merely permutes plain draws.
  const long long n = 1000;
  const int campaigns = 40;
  double plain_sq = 0.0, lhs_sq = 0.0;
  for (int s = 0; s < campaigns; ++s) {
    for (bool stratified : {false, true}) {
      DispersionEntry entry{};
      entry.target = DispersionTargetId::kCharge;
      entry.kind = DistributionKind::kNormal;
      entry.dimension = 1;
      entry.sigma[0] = 1.0;
      DispersionPlan plan = lhs_plan(entry, n, 1000 + static_cast<unsigned long long>(s));
      plan.entries[0].latin_hypercube = stratified;
      double mean = 0.0;
      SampleDraws draws;
      for (long long i = 0; i < n; ++i) {
        draw_sample(plan, i, &draws);
        mean += draws.value[static_cast<int>(entry.target)][0];
      }
      mean /= static_cast<double>(n);
      (stratified ? lhs_sq : plain_sq) += mean * mean;
    }
  }
  const double se = 1.0 / std::sqrt(static_cast<double>(n));
  const double plain_rms = std::sqrt(plain_sq / campaigns);
  const double lhs_rms = std::sqrt(lhs_sq / campaigns);
  INFO("plain RMS " << plain_rms << ", LHS RMS " << lhs_rms << ", 1/sqrt(N) " << se);
  CHECK(plain_rms > 0.6 * se);
  CHECK(plain_rms < 1.5 * se);
  CHECK(lhs_rms < 0.05 * se);
}

TEST_CASE("LHS draws outside the sample range are NaN", "[dispersion]") {
  DispersionEntry entry{};
  entry.target = DispersionTargetId::kMass;
  entry.kind = DistributionKind::kNormal;
  entry.dimension = 1;
  entry.mean[0] = 1.0;
  entry.sigma[0] = 0.1;
  const DispersionPlan plan = lhs_plan(entry, 10, 81);
  SampleDraws draws;
  draw_sample(plan, 9, &draws);
  CHECK(std::isfinite(draws.value[static_cast<int>(entry.target)][0]));
  draw_sample(plan, 10, &draws);
  CHECK(std::isnan(draws.value[static_cast<int>(entry.target)][0]));
  draw_sample(plan, -1, &draws);
  CHECK(std::isnan(draws.value[static_cast<int>(entry.target)][0]));
}

}  // namespace
}  // namespace eglider
