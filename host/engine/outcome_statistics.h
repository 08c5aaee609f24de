#pragma once
// Outcome counts and the hold probability with its Wilson score interval.
#include <array>
#include <vector>

#include "host/engine/outcome_names.h"
#include "kernels/engine/sample_result.h"

namespace eglider {

struct ProportionInterval {
  double estimate;
  double low;
  double high;
};

// Wilson score interval for k successes in n trials at normal quantile z (1.959963984540054 for
// 95%): well-behaved at k = 0 and k = n, unlike the Wald interval.
ProportionInterval wilson_interval(long long k, long long n, double z = 1.959963984540054);

struct OutcomeSummary {
  long long samples = 0;
  std::array<long long, kSampleOutcomeCount> counts{};
  ProportionInterval hold_probability{0.0, 0.0, 0.0};
};

OutcomeSummary summarize_outcomes(const std::vector<SampleResult>& results);
OutcomeSummary summary_from_counts(const std::array<long long, kSampleOutcomeCount>& counts);

}  // namespace eglider
