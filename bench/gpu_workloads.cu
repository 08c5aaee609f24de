// The benchmark's GPU kernels. bench_propagate_kernel is the product's propagate_kernel
// (kernels/gpu/gpu_propagate.cu: one thread per sample, results[i] = propagate(rhs, settings,
// initial[i], observer)) with three bench-only switches, each compiled away when off:
//   kPerSampleQm  W3: the sample's charge-to-mass ratio read from an array (the campaign kernel
//                 gets it from its draws the same way);
//   kTrajectory   W4: a DecimatingObserver stores every k-th state into a device buffer. The
//                 product's GPU path has no trajectory output (eglider run --trajectories
//                 re-propagates the first K samples on the CPU), so this observer is bench code
//                 driven by eglider's own propagate_rk4 loop;
//   kRk4Only      calls propagate_rk4 directly instead of the runtime integrator switch of
//                 propagate(), which compiles both RK4 and dopri5 into the product kernels: the
//                 "rk4-only" variants show what the switch costs in registers and time.
// The product kernel names (propagate_kernel, sample_kernel) are left to the product; this one
// is bench_propagate_kernel so that ncu --kernel-name regex:bench_propagate_kernel picks it alone.
#include <cuda_runtime.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <type_traits>

#include "bench/gpu_workloads.h"
#include "kernels/gpu/cuda_check.h"
#include "kernels/gpu/device_buffer.cuh"
#include "kernels/gpu/texture_field.cuh"

namespace eglider::bench {

using Result = PropagationResult<kTranslationalStateSize>;
constexpr int kRecordDoubles = 7;  // t, x, y, z, vx, vy, vz

bool find_device(DeviceInfo* info) {
  int count = 0;
  if (cudaGetDeviceCount(&count) != cudaSuccess || count == 0) {
    cudaGetLastError();
    return false;
  }
  cudaDeviceProp prop{};
  EGLIDER_CUDA_CHECK(cudaGetDeviceProperties(&prop, 0));
  DeviceInfo d;
  d.name = prop.name;
  d.sm_count = prop.multiProcessorCount;
  EGLIDER_CUDA_CHECK(cudaDeviceGetAttribute(&d.clock_khz, cudaDevAttrClockRate, 0));
  d.cc_major = prop.major;
  d.cc_minor = prop.minor;
  EGLIDER_CUDA_CHECK(cudaDriverGetVersion(&d.driver_version));
  EGLIDER_CUDA_CHECK(cudaRuntimeGetVersion(&d.runtime_version));
  d.max_threads_per_sm = prop.maxThreadsPerMultiProcessor;
  d.l2_bytes = prop.l2CacheSize;
  d.total_memory_bytes = static_cast<long long>(prop.totalGlobalMem);
  // FP64 FMA lanes per SM: 64 on GP100, GV100, GA100, GH100 and GB100/GB200 (x2 flops each);
  // the consumer parts run FP64 at 1/32 or 1/64 and are left at 0 (unknown here).
  const int cc = 10 * prop.major + prop.minor;
  const int fp64_lanes = (cc == 60 || cc == 70 || cc == 80 || cc == 90 || cc == 100) ? 64 : 0;
  d.fp64_peak_flops = 2.0 * fp64_lanes * d.sm_count * (d.clock_khz * 1e3);
  int memory_khz = 0, bus_bits = 0;
  EGLIDER_CUDA_CHECK(cudaDeviceGetAttribute(&memory_khz, cudaDevAttrMemoryClockRate, 0));
  EGLIDER_CUDA_CHECK(cudaDeviceGetAttribute(&bus_bits, cudaDevAttrGlobalMemoryBusWidth, 0));
  d.memory_bandwidth_bytes_s = 2.0 * memory_khz * 1e3 * bus_bits / 8.0;  // double data rate
  *info = d;
  return true;
}

long long device_free_bytes() {
  size_t free_bytes = 0, total = 0;
  EGLIDER_CUDA_CHECK(cudaMemGetInfo(&free_bytes, &total));
  return static_cast<long long>(free_bytes);
}

const char* field_path_name(FieldPath path) {
  switch (path) {
    case FieldPath::kUniform:
      return "uniform";
    case FieldPath::kHardwareLinear:
      return "hw-linear";
    case FieldPath::kPrecise:
      return "precise";
    case FieldPath::kGlobalFp64:
      return "global-fp64";
    case FieldPath::kCellCached:
      return "cell-cached";
  }
  return "?";
}

struct BenchField::Impl {
  FieldPath path = FieldPath::kUniform;
  UniformField uniform{};
  std::unique_ptr<DeviceTexture> texture;  // W2(a), W2(b): the product's DeviceTexture
  DeviceBuffer<double> nodes;              // W2(c): FP64 nodes, as potential_map_gpu does
  GridField device_grid{};
  long long bytes = 0;
};

BenchField::BenchField(const UniformField& uniform) : impl_(std::make_unique<Impl>()) {
  impl_->path = FieldPath::kUniform;
  impl_->uniform = uniform;
}

BenchField::BenchField(const GridField& host_grid, FieldPath path)
    : impl_(std::make_unique<Impl>()) {
  impl_->path = path;
  const GridGeometry& g = host_grid.geometry;
  const long long nodes = static_cast<long long>(g.nodes[0]) * g.nodes[1] * g.nodes[2];
  if (path == FieldPath::kGlobalFp64) {
    const size_t values = 4ull * static_cast<size_t>(nodes);
    impl_->nodes = device_alloc<double>(values);
    EGLIDER_CUDA_CHECK(cudaMemcpy(impl_->nodes.get(), host_grid.nodes, values * sizeof(double),
                                  cudaMemcpyHostToDevice));
    impl_->device_grid = host_grid;
    impl_->device_grid.nodes = impl_->nodes.get();
    impl_->bytes = static_cast<long long>(values * sizeof(double));
  } else if (path == FieldPath::kPrecise || path == FieldPath::kHardwareLinear ||
             path == FieldPath::kCellCached) {
    impl_->texture = std::make_unique<DeviceTexture>(host_grid, path == FieldPath::kHardwareLinear
                                                                    ? TextureMode::kHardwareLinear
                                                                    : TextureMode::kPrecise);
    impl_->bytes = nodes * static_cast<long long>(sizeof(float4));
  } else {
    throw std::invalid_argument("BenchField: a grid needs a gridded field path");
  }
}

BenchField::~BenchField() = default;
FieldPath BenchField::path() const {
  return impl_->path;
}
long long BenchField::device_bytes() const {
  return impl_->bytes;
}

namespace {

// W4's observer: record r of sample i lands at out[(r * 7 + c) * n + i], so a warp's stores of
// one component are 32 consecutive doubles (coalesced). Called at t = 0 and after every accepted
// step (and at a terminal event); keeps calls 0, k, 2k, ... up to `capacity` records.
struct DecimatingObserver {
  double* out;
  long long n;
  long long sample;
  int every;
  int capacity;
  int countdown = 1;
  int stored = 0;

  template <int N>
  __device__ void operator()(double t_s, const StateVector<N>& s) {
    if (--countdown != 0)
      return;
    countdown = every;
    if (stored >= capacity)
      return;
    double* base = out + static_cast<long long>(stored) * kRecordDoubles * n + sample;
    base[0] = t_s;
#pragma unroll
    for (int c = 0; c < 6; ++c)
      base[(c + 1) * n] = s.y[c];
    ++stored;
  }
};

template <bool kRk4Only, class Rhs, class Observer>
__device__ __forceinline__ Result propagate_one(const Rhs& f, const PropagationSettings& settings,
                                                const TranslationalState& y0, Observer& observer) {
  if constexpr (kRk4Only) {
    return propagate_rk4(f, settings, y0, observer);
  } else {
    return propagate(f, settings, y0, observer);
  }
}

template <class Field, bool kPerSampleQm, bool kTrajectory, bool kRk4Only>
__global__ void bench_propagate_kernel(TranslationalRhs<Field, PointMassGravity> rhs,
                                       PropagationSettings settings,
                                       const TranslationalState* __restrict__ initial,
                                       const double* __restrict__ qm, Result* results,
                                       long long count, double* trajectory, int every,
                                       int capacity) {
  const long long i = blockIdx.x * static_cast<long long>(blockDim.x) + threadIdx.x;
  if (i >= count)
    return;
  TranslationalRhs<Field, PointMassGravity> f = rhs;
  if constexpr (kPerSampleQm)
    f.model.charge_to_mass_C_kg = qm[i];
  if constexpr (kTrajectory) {
    DecimatingObserver observer{trajectory, count, i, every, capacity};
    results[i] = propagate_one<kRk4Only>(f, settings, initial[i], observer);
  } else {
    NullObserver observer;
    results[i] = propagate_one<kRk4Only>(f, settings, initial[i], observer);
  }
}

struct Totals {
  unsigned long long accepted, rejected, rhs;
  unsigned long long outcomes[7];
  unsigned long long warp_lane_slots;  // sum over warps of (valid lanes x max trials)
  unsigned long long inside;
};

// Untimed: sums the per-sample counters with warp reductions, then one atomic per warp.
template <class Field>
__global__ void reduce_results_kernel(Field field, const Result* __restrict__ results,
                                      long long count, Totals* totals) {
  const long long i = blockIdx.x * static_cast<long long>(blockDim.x) + threadIdx.x;
  const bool valid = i < count;
  unsigned accepted = 0, rejected = 0, rhs = 0, inside = 0;
  int outcome = -1;
  if (valid) {
    const Result& r = results[i];
    accepted = static_cast<unsigned>(r.accepted_steps);
    rejected = static_cast<unsigned>(r.rejected_steps);
    rhs = static_cast<unsigned>(r.rhs_evaluations);
    outcome = static_cast<int>(r.outcome);
    inside = field.domain_distance_m(position_m(r.final_state)) > 0.0 ? 1u : 0u;
  }
  const unsigned full = 0xffffffffu;
  const unsigned trials = accepted + rejected;
  const unsigned lanes = __popc(__ballot_sync(full, valid));
  const unsigned warp_max = __reduce_max_sync(full, trials);
  const unsigned long long sum_accepted = __reduce_add_sync(full, accepted);
  const unsigned long long sum_rejected = __reduce_add_sync(full, rejected);
  const unsigned long long sum_rhs = __reduce_add_sync(full, rhs);
  const unsigned long long sum_inside = __reduce_add_sync(full, inside);
  unsigned per_outcome[7];
#pragma unroll
  for (int k = 0; k < 7; ++k)
    per_outcome[k] = __popc(__ballot_sync(full, outcome == k));
  if ((threadIdx.x & 31) == 0 && lanes > 0) {
    atomicAdd(&totals->accepted, sum_accepted);
    atomicAdd(&totals->rejected, sum_rejected);
    atomicAdd(&totals->rhs, sum_rhs);
    atomicAdd(&totals->inside, sum_inside);
    atomicAdd(&totals->warp_lane_slots, static_cast<unsigned long long>(lanes) * warp_max);
#pragma unroll
    for (int k = 0; k < 7; ++k)
      if (per_outcome[k])
        atomicAdd(&totals->outcomes[k], static_cast<unsigned long long>(per_outcome[k]));
  }
}

template <class Field>
using KernelPtr = void (*)(TranslationalRhs<Field, PointMassGravity>, PropagationSettings,
                           const TranslationalState*, const double*, Result*, long long, double*,
                           int, int);

// Only the combinations the workloads use are instantiated (each one compiles the whole
// propagation loop): per-sample Q/M and trajectories with the texture field only.
template <class Field>
KernelPtr<Field> pick_kernel(bool per_sample_qm, bool trajectory, bool rk4_only) {
  if constexpr (std::is_same_v<Field, TextureField> ||
                std::is_same_v<Field, CellCachedTextureField>) {
    if (per_sample_qm && !trajectory && !rk4_only)
      return bench_propagate_kernel<Field, true, false, false>;
  }
  if constexpr (std::is_same_v<Field, TextureField>) {
    if (!per_sample_qm && trajectory && !rk4_only)
      return bench_propagate_kernel<Field, false, true, false>;
  }
  if constexpr (!std::is_same_v<Field, GridField> &&
                !std::is_same_v<Field, CellCachedTextureField>) {
    if (!per_sample_qm && !trajectory && rk4_only)
      return bench_propagate_kernel<Field, false, false, true>;
  }
  if (!per_sample_qm && !trajectory && !rk4_only)
    return bench_propagate_kernel<Field, false, false, false>;
  throw std::invalid_argument("bench: kernel variant not instantiated for this field");
}

template <class Field>
KernelInfo kernel_info(KernelPtr<Field> kernel, int block) {
  cudaFuncAttributes attr{};
  EGLIDER_CUDA_CHECK(cudaFuncGetAttributes(&attr, kernel));
  int blocks_per_sm = 0;
  EGLIDER_CUDA_CHECK(
      cudaOccupancyMaxActiveBlocksPerMultiprocessor(&blocks_per_sm, kernel, block, 0));
  cudaDeviceProp prop{};
  EGLIDER_CUDA_CHECK(cudaGetDeviceProperties(&prop, 0));
  KernelInfo info;
  info.registers = attr.numRegs;
  info.local_bytes = static_cast<long long>(attr.localSizeBytes);
  info.block = block;
  info.blocks_per_sm = blocks_per_sm;
  info.occupancy =
      static_cast<double>(blocks_per_sm) * block / std::max(1, prop.maxThreadsPerMultiProcessor);
  return info;
}

// Owns a pair of CUDA events.
class Events {
 public:
  Events() {
    EGLIDER_CUDA_CHECK(cudaEventCreate(&start_));
    EGLIDER_CUDA_CHECK(cudaEventCreate(&stop_));
  }
  ~Events() {
    cudaEventDestroy(start_);
    cudaEventDestroy(stop_);
  }
  Events(const Events&) = delete;
  Events& operator=(const Events&) = delete;
  cudaEvent_t start() const { return start_; }
  cudaEvent_t stop() const { return stop_; }

 private:
  cudaEvent_t start_ = nullptr, stop_ = nullptr;
};

long long rk4_step_count(const PropagationSettings& s) {
  return static_cast<long long>(std::ceil(s.duration_s / s.step_s - 1e-9));
}

int trajectory_capacity(long long every, long long steps) {
  // Observer calls: t = 0, one per accepted step, and at most one more at a terminal event.
  return every > 0 ? static_cast<int>((steps + 2 + every - 1) / every) : 0;
}

template <class Field>
GpuRunStats run_with_field(const Field& field, const DynamicsModel& model,
                           const PropagationSettings& settings, const TranslationalState* initial,
                           long long n, const double* per_sample_qm, const GpuRunOptions& options,
                           bool rk4_only) {
  GpuRunStats stats;
  if (n <= 0)
    return stats;
  const size_t count = static_cast<size_t>(n);
  const bool trajectory = options.trajectory_every > 0;
  const long long steps = rk4_step_count(settings);
  const int capacity = trajectory_capacity(options.trajectory_every, steps);
  const KernelPtr<Field> kernel =
      pick_kernel<Field>(per_sample_qm != nullptr, trajectory, rk4_only);

  DeviceBuffer<TranslationalState> d_initial = device_alloc<TranslationalState>(count);
  EGLIDER_CUDA_CHECK(cudaMemcpy(d_initial.get(), initial, count * sizeof(TranslationalState),
                                cudaMemcpyHostToDevice));
  DeviceBuffer<double> d_qm;
  if (per_sample_qm) {
    d_qm = device_alloc<double>(count);
    EGLIDER_CUDA_CHECK(
        cudaMemcpy(d_qm.get(), per_sample_qm, count * sizeof(double), cudaMemcpyHostToDevice));
  }
  DeviceBuffer<Result> d_results = device_zeros<Result>(count);
  DeviceBuffer<double> d_trajectory;
  if (trajectory) {
    const size_t values = static_cast<size_t>(capacity) * kRecordDoubles * count;
    d_trajectory = device_alloc<double>(values);
    // Touch every page once so the first timed run does not pay for first-touch mapping.
    EGLIDER_CUDA_CHECK(cudaMemset(d_trajectory.get(), 0, values * sizeof(double)));
  }

  const TranslationalRhs<Field, PointMassGravity> rhs{model, field};
  const int block = options.block;
  const unsigned grid = static_cast<unsigned>((n + block - 1) / block);
  const auto launch = [&] {
    kernel<<<grid, block>>>(rhs, settings, d_initial.get(), d_qm.get(), d_results.get(), n,
                            d_trajectory.get(), static_cast<int>(options.trajectory_every),
                            capacity);
    EGLIDER_CUDA_CHECK(cudaGetLastError());
  };
  for (int w = 0; w < options.warmup; ++w)
    launch();
  EGLIDER_CUDA_CHECK(cudaDeviceSynchronize());
  const Events events;
  for (int r = 0; r < options.repeats; ++r) {
    EGLIDER_CUDA_CHECK(cudaEventRecord(events.start()));
    launch();
    EGLIDER_CUDA_CHECK(cudaEventRecord(events.stop()));
    EGLIDER_CUDA_CHECK(cudaEventSynchronize(events.stop()));
    float ms = 0.0f;
    EGLIDER_CUDA_CHECK(cudaEventElapsedTime(&ms, events.start(), events.stop()));
    stats.times_s.push_back(ms * 1e-3);
  }

  DeviceBuffer<Totals> d_totals = device_zeros<Totals>(1);
  reduce_results_kernel<<<grid, block>>>(field, d_results.get(), n, d_totals.get());
  EGLIDER_CUDA_CHECK(cudaGetLastError());
  Totals totals{};
  EGLIDER_CUDA_CHECK(cudaMemcpy(&totals, d_totals.get(), sizeof(Totals), cudaMemcpyDeviceToHost));
  stats.accepted_steps = static_cast<double>(totals.accepted);
  stats.rejected_steps = static_cast<double>(totals.rejected);
  stats.rhs_evaluations = static_cast<double>(totals.rhs);
  for (int k = 0; k < 7; ++k)
    stats.outcome_counts[k] = static_cast<long long>(totals.outcomes[k]);
  stats.active_lane_fraction =
      totals.warp_lane_slots
          ? static_cast<double>(totals.accepted + totals.rejected) / totals.warp_lane_slots
          : 1.0;
  stats.inside_domain_fraction = static_cast<double>(totals.inside) / static_cast<double>(n);
  stats.kernel = kernel_info<Field>(kernel, block);
  stats.device_bytes_per_sample =
      gpu_bytes_per_sample(per_sample_qm != nullptr, options.trajectory_every, steps);
  if (trajectory) {
    // Records actually stored: ceil(calls / k) per sample, calls = accepted steps + 1 (t = 0).
    stats.trajectory_bytes = static_cast<long long>(
        (stats.accepted_steps + n) / options.trajectory_every * kRecordDoubles * sizeof(double));
  }
  if (options.keep_final_states) {
    const std::vector<Result> results = host_copy_of(d_results, count);
    stats.final_states.reserve(count);
    for (const Result& r : results)
      stats.final_states.push_back(r.final_state);
  }
  return stats;
}

}  // namespace

long long gpu_bytes_per_sample(bool per_sample_qm, long long trajectory_every, long long steps) {
  long long bytes = static_cast<long long>(sizeof(TranslationalState) + sizeof(Result));
  if (per_sample_qm)
    bytes += sizeof(double);
  bytes += static_cast<long long>(trajectory_capacity(trajectory_every, steps)) * kRecordDoubles *
           static_cast<long long>(sizeof(double));
  return bytes;
}

GpuRunStats run_gpu_propagation(const DynamicsModel& model, const BenchField& field,
                                const PropagationSettings& settings,
                                const TranslationalState* initial, long long n,
                                const double* per_sample_qm, const GpuRunOptions& options) {
  const BenchField::Impl& f = field.impl();
  const bool rk4_only = options.rk4_only;
  switch (f.path) {
    case FieldPath::kUniform:
      return run_with_field(f.uniform, model, settings, initial, n, per_sample_qm, options,
                            rk4_only);
    case FieldPath::kGlobalFp64:
      return run_with_field(f.device_grid, model, settings, initial, n, per_sample_qm, options,
                            rk4_only);
    case FieldPath::kPrecise:
    case FieldPath::kHardwareLinear:
      return run_with_field(f.texture->sampler(), model, settings, initial, n, per_sample_qm,
                            options, rk4_only);
    case FieldPath::kCellCached:
      return run_with_field(CellCachedTextureField{f.texture->sampler(), {}}, model, settings,
                            initial, n, per_sample_qm, options, rk4_only);
  }
  throw std::invalid_argument("bench: unknown field path");
}

}  // namespace eglider::bench
