#pragma once
// Per-sample outputs of a campaign, indexed by sample: the slot of sample i is the same whatever
// backend, thread count or batch size produced it.
#include <functional>
#include <vector>

#include "kernels/dispersion/dispersion_plan.h"
#include "kernels/engine/sample_result.h"

namespace eglider {

struct SampleOutputs {
  std::vector<SampleResult> results;
  std::vector<SampleDraws> draws;  // the values actually applied to every sample

  void resize(long long count) {
    results.resize(static_cast<size_t>(count));
    draws.resize(static_cast<size_t>(count));
  }
};

// Called with the number of samples finished so far (from one thread at a time).
using ProgressCallback = std::function<void(long long samples_done)>;

}  // namespace eglider
