#include <thrust/count.h>
#include <thrust/execution_policy.h>

#include "kernels/engine/run_sample.h"
#include "kernels/gpu/cuda_check.h"
#include "kernels/gpu/device_buffer.cuh"
#include "kernels/gpu/gpu_engine.h"
#include "kernels/gpu/texture_field.cuh"

namespace eglider {
namespace {

constexpr int kThreadsPerBlock = 128;

__global__ void __launch_bounds__(kThreadsPerBlock)
    draw_kernel(const DispersionPlan* __restrict__ plan, long long first, long long count,
                SampleDraws* draws) {
  const long long i = blockIdx.x * static_cast<long long>(blockDim.x) + threadIdx.x;
  if (i >= count)
    return;
  draw_sample(*plan, first + i, &draws[i]);
}

template <class Field>
__global__ void __launch_bounds__(kThreadsPerBlock)
    sample_kernel(EngineSettings settings, Field field, const SampleDraws* __restrict__ draws,
                  long long count, SampleResult* results) {
  const long long i = blockIdx.x * static_cast<long long>(blockDim.x) + threadIdx.x;
  if (i >= count)
    return;
  results[i] = simulate_sample(settings, field, draws[i]);
}

struct HasOutcome {
  SampleOutcome outcome;
  __device__ bool operator()(const SampleResult& r) const { return r.outcome == outcome; }
};

}  // namespace

struct GpuEngine::Impl {
  EngineSettings settings;
  std::variant<NoField, UniformField, GridField> field;
  std::unique_ptr<DeviceTexture> texture;
  DeviceBuffer<DispersionPlan> plan;
  DeviceBuffer<SampleResult> results;
  DeviceBuffer<SampleDraws> draws;
  long long capacity = 0;
};

GpuEngine::GpuEngine(const EngineSettings& settings,
                     const std::variant<NoField, UniformField, GridField>& field, TextureMode mode,
                     const DispersionPlan& plan)
    : impl_(std::make_unique<Impl>()) {
  impl_->settings = settings;
  impl_->field = field;
  if (const GridField* grid = std::get_if<GridField>(&field)) {
    impl_->texture = std::make_unique<DeviceTexture>(*grid, mode);
  }
  impl_->plan = device_alloc<DispersionPlan>(1);
  EGLIDER_CUDA_CHECK(
      cudaMemcpy(impl_->plan.get(), &plan, sizeof(DispersionPlan), cudaMemcpyHostToDevice));
}

GpuEngine::~GpuEngine() = default;

size_t GpuEngine::bytes_per_sample() {
  return sizeof(SampleResult) + sizeof(SampleDraws);
}

void GpuEngine::run_batch(long long first, long long count, SampleResult* results,
                          SampleDraws* draws,
                          std::array<long long, kSampleOutcomeCount>* outcome_counts) {
  if (count <= 0)
    return;
  Impl& s = *impl_;
  if (count > s.capacity) {
    s.results = device_alloc<SampleResult>(static_cast<size_t>(count));
    s.draws = device_alloc<SampleDraws>(static_cast<size_t>(count));
    s.capacity = count;
  }
  EGLIDER_CUDA_CHECK(cudaMemset(s.results.get(), 0, count * sizeof(SampleResult)));
  EGLIDER_CUDA_CHECK(cudaMemset(s.draws.get(), 0, count * sizeof(SampleDraws)));
  const int block = kThreadsPerBlock;
  const unsigned grid = static_cast<unsigned>((count + block - 1) / block);
  draw_kernel<<<grid, block>>>(s.plan.get(), first, count, s.draws.get());
  EGLIDER_CUDA_CHECK(cudaGetLastError());
  if (s.texture) {
    sample_kernel<<<grid, block>>>(s.settings, s.texture->sampler(), s.draws.get(), count,
                                   s.results.get());
  } else if (const UniformField* uniform = std::get_if<UniformField>(&s.field)) {
    sample_kernel<<<grid, block>>>(s.settings, *uniform, s.draws.get(), count, s.results.get());
  } else {
    sample_kernel<<<grid, block>>>(s.settings, NoField{}, s.draws.get(), count, s.results.get());
  }
  EGLIDER_CUDA_CHECK(cudaGetLastError());
  EGLIDER_CUDA_CHECK(cudaDeviceSynchronize());
  for (int k = 0; k < kSampleOutcomeCount; ++k) {
    (*outcome_counts)[k] +=
        thrust::count_if(thrust::device, s.results.get(), s.results.get() + count,
                         HasOutcome{static_cast<SampleOutcome>(k)});
  }
  EGLIDER_CUDA_CHECK(cudaGetLastError());
  EGLIDER_CUDA_CHECK(
      cudaMemcpy(results, s.results.get(), count * sizeof(SampleResult), cudaMemcpyDeviceToHost));
  EGLIDER_CUDA_CHECK(
      cudaMemcpy(draws, s.draws.get(), count * sizeof(SampleDraws), cudaMemcpyDeviceToHost));
}

}  // namespace eglider
