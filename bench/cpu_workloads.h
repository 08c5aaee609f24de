#pragma once
// The CPU peers: eglider's CPU backend structure (host/engine/cpu_backend.cpp: all host threads
// take chunks of 64 samples from a shared counter and run the shared loop body per sample) over
// the same propagate() the GPU kernels run, and the product CPU backend itself
// (run_samples_cpu) on a campaign. Wall time with std::chrono::steady_clock.
#include <array>
#include <string>
#include <vector>

#include "host/model/campaign_settings.h"
#include "kernels/engine/sample_result.h"
#include "kernels/fields/analytic_fields.h"
#include "kernels/fields/grid_field.h"
#include "kernels/gpu/gpu_engine.h"
#include "kernels/physics/dynamics.h"
#include "kernels/propagate.h"

namespace eglider::bench {

struct CpuInfo {
  std::string model;
  int logical_cpus = 0;    // std::thread::hardware_concurrency(): what eglider's backend uses
  int physical_cores = 0;  // distinct (physical id, core id) pairs in /proc/cpuinfo; 0 unknown
};
CpuInfo cpu_info();

struct CpuRunStats {
  std::vector<double> times_s;
  double accepted_steps = 0.0;
  double rhs_evaluations = 0.0;
  std::array<long long, 7> outcome_counts{};
  int threads = 0;
};

// propagate(TranslationalRhs{model, field}, settings, initial[i]) for i < n on `threads` threads
// (0: all); exactly one of uniform / grid is non-null (grid: FP64 nodes in host memory, the CPU
// backend's field path).
CpuRunStats run_cpu_propagation(const DynamicsModel& model, const UniformField* uniform,
                                const GridField* grid, const PropagationSettings& settings,
                                const TranslationalState* initial, long long n, int threads,
                                int warmup, int repeats);

// The product engines on `campaign` (its field, dispersions and propagation settings):
// GpuEngine::run_batch (one batch: draws, propagation with the hold tracker, classification,
// device outcome counts, results and draws copied to the host) and run_samples_cpu.
struct EngineRunStats {
  std::vector<double> times_s;
  double traj_steps = 0.0;  // RK4: sum over samples of t_final / step
  std::array<long long, kSampleOutcomeCount> outcomes{};
  long long device_bytes_per_sample = 0;
  int threads = 0;
};
EngineRunStats run_engine_gpu(const CampaignSettings& campaign, long long n, int warmup,
                              int repeats, GpuEngineTuning tuning = {});
EngineRunStats run_engine_cpu(const CampaignSettings& campaign, long long n, int threads,
                              int warmup, int repeats);

// eglider's product entry point propagate_batch_gpu (kernels/gpu/gpu_propagate.h), timed as the
// caller sees it: allocation, copies in and out, the kernel, with the field bound by the product
// (uniform, or a GridField through its precise texture). Wall time per call.
std::vector<double> time_product_propagate_gpu(const DynamicsModel& model,
                                               const UniformField* uniform, const GridField* grid,
                                               const PropagationSettings& settings,
                                               const std::vector<TranslationalState>& initial,
                                               int warmup, int repeats);

}  // namespace eglider::bench
