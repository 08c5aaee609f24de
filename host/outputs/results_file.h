#pragma once
// The campaign results file (HDF5, docs/results-format.md): self-describing (format, version,
// git sha, seed, backend, device, resolved campaign), one dataset per per-sample quantity with
// the sample index first, SI units in every `units` attribute.
#include <string>

#include "fields/field_data.h"
#include "host/base/hdf5.h"
#include "host/engine/campaign_runner.h"
#include "host/engine/outcome_statistics.h"
#include "host/engine/sample_batch.h"
#include "host/engine/sample_trajectories.h"
#include "host/model/campaign_settings.h"

namespace eglider {

inline constexpr const char* kResultsFormat = "eglider-results";
inline constexpr int kResultsFormatVersion = 1;

// Writes the file at `path` itself and returns it open, for the caller to add what it records
// (the command line, /basin, /comparison) before it renames the file into place; `field` is
// null for analytic fields.
h5::Handle create_results_file(const std::string& path, const CampaignSettings& settings,
                               const FieldData* field, const SampleOutputs& outputs,
                               const OutcomeSummary& summary, const RunInfo& run,
                               const std::vector<SampleTrajectory>& trajectories = {});

// The same, written through `path`.partial renamed into place, so a failure leaves no
// complete-looking file.
void write_results_file(const std::string& path, const CampaignSettings& settings,
                        const FieldData* field, const SampleOutputs& outputs,
                        const OutcomeSummary& summary, const RunInfo& run,
                        const std::vector<SampleTrajectory>& trajectories = {});

}  // namespace eglider
