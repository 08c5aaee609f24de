#pragma once
// The campaign results file (HDF5, docs/results-format.md): self-describing (format, version,
// git sha, seed, backend, device, resolved campaign), one dataset per per-sample quantity with
// the sample index first, SI units in every `units` attribute.
#include <string>

#include "fields/field_data.h"
#include "host/engine/campaign_runner.h"
#include "host/engine/outcome_statistics.h"
#include "host/engine/sample_batch.h"
#include "host/engine/sample_trajectories.h"
#include "host/model/campaign_settings.h"

namespace eglider {

inline constexpr const char* kResultsFormat = "eglider-results";
inline constexpr int kResultsFormatVersion = 1;

// Writes through `path`.partial renamed into place, so a failed run leaves no complete-looking
// file. `field` is null for analytic fields.
void write_results_file(const std::string& path, const CampaignSettings& settings,
                        const FieldData* field, const SampleOutputs& outputs,
                        const OutcomeSummary& summary, const RunInfo& run,
                        const std::vector<SampleTrajectory>& trajectories = {});

}  // namespace eglider
