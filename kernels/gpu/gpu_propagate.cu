#include "kernels/gpu/cuda_check.h"
#include "kernels/gpu/device_buffer.cuh"
#include "kernels/gpu/gpu_propagate.h"
#include "kernels/gpu/texture_field.cuh"

namespace eglider {
namespace {

using Result = PropagationResult<kTranslationalStateSize>;

template <class Field>
__global__ void propagate_kernel(TranslationalRhs<Field> rhs, PropagationSettings settings,
                                 const TranslationalState* __restrict__ initial, Result* results,
                                 long long count) {
  const long long i = blockIdx.x * static_cast<long long>(blockDim.x) + threadIdx.x;
  if (i >= count)
    return;
  NullObserver observer;
  results[i] = propagate(rhs, settings, initial[i], observer);
}

template <class Field>
std::vector<Result> launch(const DynamicsModel& model, const Field& field,
                           const PropagationSettings& settings,
                           const std::vector<TranslationalState>& initial_states) {
  const size_t count = initial_states.size();
  if (count == 0)
    return {};
  const auto d_initial = device_copy_of(initial_states);
  const auto d_results = device_zeros<Result>(count);
  const int block = 128;
  const size_t grid = (count + block - 1) / block;
  propagate_kernel<<<static_cast<unsigned>(grid), block>>>(
      TranslationalRhs<Field>{model, field}, settings, d_initial.get(), d_results.get(),
      static_cast<long long>(count));
  EGLIDER_CUDA_CHECK(cudaGetLastError());
  EGLIDER_CUDA_CHECK(cudaDeviceSynchronize());
  return host_copy_of(d_results, count);
}

}  // namespace

std::vector<Result> propagate_batch_gpu(const DynamicsModel& model, const UniformField& field,
                                        const PropagationSettings& settings,
                                        const std::vector<TranslationalState>& initial_states) {
  return launch(model, field, settings, initial_states);
}

std::vector<Result> propagate_batch_gpu(const DynamicsModel& model, const GridField& field,
                                        TextureMode mode, const PropagationSettings& settings,
                                        const std::vector<TranslationalState>& initial_states) {
  const DeviceTexture texture(field, mode);
  return launch(model, texture.sampler(), settings, initial_states);
}

}  // namespace eglider
