#pragma once
// Runs a campaign on the chosen backend in batches and aggregates its statistics.
#include <memory>
#include <string>

#include "fields/field_data.h"
#include "host/campaign/campaign_settings.h"
#include "host/campaign/model_factory.h"
#include "host/engine/outcome_statistics.h"
#include "host/engine/results_file.h"
#include "host/engine/sample_batch.h"
#include "host/engine/sample_trajectories.h"
#include "kernels/gpu/gpu_field.h"

namespace eglider {

struct RunRequest {
  BackendChoice backend = BackendChoice::kAuto;
  long long samples = 0;
  unsigned long long seed = 1;
  int threads = 0;  // CPU backend; 0: all cores
  long long batch_size = 1 << 20;
  TextureMode texture_mode = TextureMode::kPrecise;
  long long trajectory_samples = 0;  // record the first K samples' trajectories
  long long trajectory_every = 10;   // every k-th accepted step
};

struct CampaignRun {
  SampleOutputs outputs;
  OutcomeSummary summary;
  RunInfo info;
  CampaignField field;  // the sampler the samples ran through, and its data
  std::vector<SampleTrajectory> trajectories;
};

// True when this build has the CUDA backend and a device is present; `name` gets its name.
bool gpu_backend_available(std::string* name);

// Throws InputError when the GPU backend is asked for and is not available.
CampaignRun run_campaign(const CampaignSettings& settings, const RunRequest& request,
                         const ProgressCallback& progress);

}  // namespace eglider
