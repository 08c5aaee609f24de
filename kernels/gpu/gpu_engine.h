#pragma once
// Host interface of the CUDA Monte Carlo backend (no CUDA headers): one thread per sample, the
// field bound once for the whole run, samples launched in batches to bound device memory.
#include <array>
#include <memory>
#include <variant>

#include "kernels/dispersion/dispersion_plan.h"
#include "kernels/engine/engine_settings.h"
#include "kernels/engine/sample_result.h"
#include "kernels/fields/analytic_fields.h"
#include "kernels/fields/grid_field.h"
#include "kernels/gpu/gpu_field.h"

namespace eglider {

class GpuEngine {
 public:
  GpuEngine(const EngineSettings& settings,
            const std::variant<NoField, UniformField, GridField>& field, TextureMode mode,
            const DispersionPlan& plan);
  ~GpuEngine();
  GpuEngine(const GpuEngine&) = delete;
  GpuEngine& operator=(const GpuEngine&) = delete;

  // Samples [first, first + count) into results[0, count) and draws[0, count) (host memory);
  // adds the batch's outcome counts, reduced on the device, to outcome_counts.
  void run_batch(long long first, long long count, SampleResult* results, SampleDraws* draws,
                 std::array<long long, kSampleOutcomeCount>* outcome_counts);

  // Device bytes per sample in flight (results + draws), for choosing batch sizes.
  static size_t bytes_per_sample();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace eglider
