#include "host/engine/outcome_statistics.h"

#include <cmath>

namespace eglider {

ProportionInterval wilson_interval(long long k, long long n, double z) {
  if (n <= 0)
    return {0.0, 0.0, 1.0};
  const double nd = static_cast<double>(n);
  const double p = static_cast<double>(k) / nd;
  const double z2 = z * z;
  const double denominator = 1.0 + z2 / nd;
  const double center = (p + z2 / (2.0 * nd)) / denominator;
  const double half = z * std::sqrt(p * (1.0 - p) / nd + z2 / (4.0 * nd * nd)) / denominator;
  return {p, std::fmax(0.0, center - half), std::fmin(1.0, center + half)};
}

OutcomeSummary summary_from_counts(const std::array<long long, kSampleOutcomeCount>& counts) {
  OutcomeSummary summary;
  summary.counts = counts;
  for (long long c : counts)
    summary.samples += c;
  summary.hold_probability =
      wilson_interval(counts[static_cast<int>(SampleOutcome::kHeld)], summary.samples);
  return summary;
}

OutcomeSummary summarize_outcomes(const std::vector<SampleResult>& results) {
  std::array<long long, kSampleOutcomeCount> counts{};
  for (const SampleResult& r : results)
    ++counts[static_cast<int>(r.outcome)];
  return summary_from_counts(counts);
}

}  // namespace eglider
