#include "host/engine/campaign_runner.h"

#include <algorithm>
#include <chrono>

#include "host/engine/sample_runner.h"

namespace eglider {

CampaignRun run_campaign(const CampaignSettings& settings, const RunRequest& request,
                         const ProgressCallback& progress) {
  SampleRunner runner(settings, request);
  CampaignRun run;
  run.field = runner.field();
  OutcomeCounts counts{};
  const auto start = std::chrono::steady_clock::now();
  if (!runner.on_gpu()) {
    runner.run(0, request.samples, &run.outputs, &counts, progress);
  } else {
    run.outputs.resize(request.samples);
    SampleOutputs batch;
    for (long long first = 0; first < request.samples; first += request.batch_size) {
      const long long count = std::min(request.batch_size, request.samples - first);
      runner.run(first, count, &batch, &counts);
      std::copy(batch.results.begin(), batch.results.end(), run.outputs.results.begin() + first);
      std::copy(batch.draws.begin(), batch.draws.end(), run.outputs.draws.begin() + first);
      if (progress)
        progress(first + count);
    }
  }
  run.summary = summary_from_counts(counts);
  run.info = runner.info();
  run.info.runtime_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  run.info.seed = request.seed;
  if (request.trajectory_samples > 0) {
    run.trajectories = record_trajectories(runner.engine(), run.field, run.outputs,
                                           request.trajectory_samples, request.trajectory_every);
  }
  return run;
}

}  // namespace eglider
