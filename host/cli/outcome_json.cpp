#include "host/cli/outcome_json.h"

#include "host/engine/outcome_names.h"

namespace eglider {

nlohmann::ordered_json outcome_counts_json(const OutcomeSummary& summary) {
  nlohmann::ordered_json outcomes;
  for (int k = 0; k < kSampleOutcomeCount; ++k)
    outcomes[sample_outcome_name(static_cast<SampleOutcome>(k))] = summary.counts[k];
  return outcomes;
}

}  // namespace eglider
