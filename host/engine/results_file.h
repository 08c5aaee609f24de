#pragma once
// The campaign results file (HDF5, docs/results-format.md): self-describing (format, version,
// git sha, seed, backend, device, resolved campaign), one dataset per per-sample quantity with
// the sample index first, SI units in every `units` attribute.
#include <string>

#include "analysis/basin_map.h"
#include "fields/field_data.h"
#include "host/campaign/campaign_settings.h"
#include "host/engine/outcome_statistics.h"
#include "host/engine/sample_batch.h"
#include "host/engine/sample_trajectories.h"

namespace eglider {

struct RunInfo {
  std::string backend;  // "cpu" or "gpu"
  std::string device;   // "NVIDIA H100 80GB HBM3" or "CPU, 16 threads"
  double runtime_s;
  unsigned long long seed;
};

// Writes through `path`.partial renamed into place, so a failed run leaves no complete-looking
// file. `field` is null for analytic fields.
void write_results_file(const std::string& path, const CampaignSettings& settings,
                        const FieldData* field, const SampleOutputs& outputs,
                        const OutcomeSummary& summary, const RunInfo& run,
                        const std::vector<SampleTrajectory>& trajectories = {},
                        const BasinMap* basin = nullptr);

}  // namespace eglider
