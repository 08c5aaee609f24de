#include "host/engine/campaign_runner.h"

#include <algorithm>
#include <chrono>

#include <fmt/format.h>

#include "host/base/errors.h"
#include "host/engine/backend_choice.h"
#include "host/engine/cpu_backend.h"
#include "host/engine/engine_factory.h"
#include "host/model/dispersion_plan_factory.h"
#include "host/model/model_factory.h"
#ifdef EGLIDER_HAVE_CUDA
#include "kernels/gpu/gpu_engine.h"
#include "kernels/gpu/gpu_propagate.h"
#endif

namespace eglider {

CampaignRun run_campaign(const CampaignSettings& settings, const RunRequest& request,
                         const ProgressCallback& progress) {
  std::string gpu_name;
  const bool have_gpu = use_gpu_backend(request.backend, &gpu_name);
  const EngineSettings engine = make_engine_settings(settings);
  const CampaignField field = make_campaign_field(settings);
  const DispersionPlan plan = make_dispersion_plan(settings, request.samples, request.seed);

  CampaignRun run;
  run.field = field;
  run.outputs.resize(request.samples);
  const auto start = std::chrono::steady_clock::now();
  if (have_gpu) {
#ifdef EGLIDER_HAVE_CUDA
    GpuEngine gpu(engine, field.sampler, request.texture_mode, plan);
    std::array<long long, kSampleOutcomeCount> counts{};
    for (long long first = 0; first < request.samples; first += request.batch_size) {
      const long long count = std::min(request.batch_size, request.samples - first);
      gpu.run_batch(first, count, run.outputs.results.data() + first,
                    run.outputs.draws.data() + first, &counts);
      if (progress)
        progress(first + count);
    }
    run.summary = summary_from_counts(counts);  // reduced on the device
    run.info.backend = "gpu";
    run.info.device = gpu_name;
#endif
  } else {
    const int threads = request.threads > 0 ? request.threads : default_cpu_threads();
    run_samples_cpu(engine, field, plan, 0, request.samples, threads, &run.outputs, progress);
    run.summary = summarize_outcomes(run.outputs.results);
    run.info.backend = "cpu";
    run.info.device = fmt::format("CPU, {} threads", threads);
  }
  run.info.runtime_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  run.info.seed = request.seed;
  if (request.trajectory_samples > 0) {
    run.trajectories = record_trajectories(engine, field, run.outputs, request.trajectory_samples,
                                           request.trajectory_every);
  }
  return run;
}

}  // namespace eglider
