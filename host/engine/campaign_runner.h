#pragma once
// Runs a campaign on the chosen backend in batches and aggregates its statistics.
#include <memory>
#include <string>

#include "fields/field_data.h"
#include "host/base/choice_table.h"
#include "host/engine/outcome_statistics.h"
#include "host/engine/sample_batch.h"
#include "host/engine/sample_trajectories.h"
#include "host/model/campaign_settings.h"
#include "host/model/model_factory.h"
#include "kernels/gpu/gpu_field.h"
#include "kernels/gpu/gpu_probe.h"

namespace eglider {

struct RunInfo {
  std::string backend;  // "cpu" or "gpu"
  std::string device;   // "NVIDIA H100 80GB HBM3" or "CPU, 16 threads"
  double runtime_s;
  unsigned long long seed;
};

// --texture: how the GPU samples a gridded field (kernels/gpu/gpu_field.h).
inline constexpr ChoiceTable<TextureMode, 2> kTextureModeChoices{
    {{"precise", TextureMode::kPrecise}, {"hardware-linear", TextureMode::kHardwareLinear}}};

struct RunRequest {
  BackendChoice backend = BackendChoice::kAuto;
  long long samples = 0;
  unsigned long long seed = 1;
  int threads = 0;                 // CPU backend; 0: all cores
  long long batch_size = 1 << 20;  // samples per GPU launch of run_campaign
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

// Host memory of a run held in memory (a basin campaign, eglider compare) for `samples`: every
// sample's result and draws, and the same again while its columns are copied out for HDF5.
// A streamed eglider run is bounded by its chunk instead (host/campaign/run_memory.h).
constexpr double campaign_run_host_bytes(long long samples) {
  return 2.0 * static_cast<double>(samples) * (sizeof(SampleResult) + sizeof(SampleDraws));
}

// All samples in memory at once (basin campaigns, eglider compare). Throws InputError when the
// GPU backend is asked for and is not available.
CampaignRun run_campaign(const CampaignSettings& settings, const RunRequest& request,
                         const ProgressCallback& progress);

}  // namespace eglider
