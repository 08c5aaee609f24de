#pragma once
// Host interface of the benchmark's GPU kernels (no CUDA headers, so bench_main.cpp is plain
// C++). Every timed kernel runs eglider's own propagate() over TranslationalRhs<Field> with one
// of the product's field samplers; see gpu_workloads.cu for what each kernel adds.
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "kernels/fields/analytic_fields.h"
#include "kernels/fields/grid_field.h"
#include "kernels/physics/dynamics.h"
#include "kernels/propagate.h"

namespace eglider::bench {

struct DeviceInfo {
  std::string name;
  int sm_count = 0;
  int clock_khz = 0;  // SM clock the driver reports (boost)
  int cc_major = 0, cc_minor = 0;
  int driver_version = 0, runtime_version = 0;
  int max_threads_per_sm = 0;
  long long l2_bytes = 0;
  long long total_memory_bytes = 0;
  // Non-tensor FP64 peak from SMs x clock x FP64 FMA lanes per SM x 2 (H100 SXM: 132 x 1.98 GHz x
  // 64 x 2 = 33.5 TFLOP/s); 0 when the architecture's lane count is not known here.
  double fp64_peak_flops = 0.0;
  // DRAM bandwidth from the memory clock and bus width (H100 SXM HBM3: 3.35e12 B/s).
  double memory_bandwidth_bytes_s = 0.0;
};

// False (no throw) when there is no usable CUDA device.
bool find_device(DeviceInfo* info);
long long device_free_bytes();

// How W2 reads the gridded field.
enum class FieldPath : int {
  kUniform = 0,         // W1: UniformField, analytic
  kHardwareLinear = 1,  // W2(a): TextureField, TextureMode::kHardwareLinear (one filtered fetch)
  kPrecise = 2,     // W2(b): TextureField, TextureMode::kPrecise (8 point fetches, FP64 weights)
  kGlobalFp64 = 3,  // W2(c): GridField over FP64 nodes in device global memory
  kCellCached = 4,  // W2(d): CellCachedTextureField, the product's: W2(b) fetching on cell change
};
const char* field_path_name(FieldPath path);

// A field resident on the device, built once and reused for every N.
class BenchField {
 public:
  explicit BenchField(const UniformField& uniform);
  BenchField(const GridField& host_grid, FieldPath path);
  ~BenchField();
  BenchField(const BenchField&) = delete;
  BenchField& operator=(const BenchField&) = delete;

  FieldPath path() const;
  long long device_bytes() const;  // the field's own storage on the device
  struct Impl;
  const Impl& impl() const { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

struct KernelInfo {
  int registers = 0;
  long long local_bytes = 0;  // per-thread local memory (spills, stack)
  int block = 0;
  int blocks_per_sm = 0;
  double occupancy = 0.0;  // theoretical: resident threads / max threads per SM
};

struct GpuRunOptions {
  int warmup = 1;
  int repeats = 5;
  int block = 128;  // the product's block size (gpu_propagate.cu, gpu_engine.cu)
  bool keep_final_states = false;
  // W4: store every k-th observer call (t = 0 and each accepted step) into a device buffer;
  // 0 = no trajectory output (NullObserver, the product kernel).
  long long trajectory_every = 0;
  // Call propagate_rk4 directly instead of propagate()'s runtime RK4/dopri5 switch.
  bool rk4_only = false;
};

struct GpuRunStats {
  std::vector<double> times_s;  // one per timed repeat (CUDA events around the kernel)
  // Summed over the ensemble for one run (every run is identical).
  double accepted_steps = 0.0;
  double rejected_steps = 0.0;
  double rhs_evaluations = 0.0;
  std::array<long long, 7> outcome_counts{};  // by eglider::Outcome
  // Divergence: sum over samples of (accepted + rejected) / sum over warps of 32 x the warp's
  // maximum; 1 = every lane busy until its warp finishes.
  double active_lane_fraction = 0.0;
  double inside_domain_fraction = 0.0;  // final positions inside the field's domain
  KernelInfo kernel;
  long long device_bytes_per_sample = 0;  // initial state + result (+ trajectory records)
  long long trajectory_bytes = 0;         // W4: bytes written per run
  std::vector<TranslationalState> final_states;
};

// One thread per sample: results[i] = propagate(rhs_i, settings, initial[i], observer), rhs_i =
// TranslationalRhs{model (charge_to_mass = per_sample_qm[i] when given), field}.
GpuRunStats run_gpu_propagation(const DynamicsModel& model, const BenchField& field,
                                const PropagationSettings& settings,
                                const TranslationalState* initial, long long n,
                                const double* per_sample_qm, const GpuRunOptions& options);

// Bytes of device memory per sample that run_gpu_propagation allocates.
long long gpu_bytes_per_sample(bool per_sample_qm, long long trajectory_every, long long steps);

}  // namespace eglider::bench
