#include <memory>

#include "kernels/gpu/cuda_check.h"
#include "kernels/gpu/gpu_propagate.h"

namespace eglider {
namespace {

using Result = PropagationResult<kTranslationalStateSize>;

template <class Field>
__global__ void propagate_kernel(TranslationalRhs<Field> rhs, PropagationSettings settings,
                                 const TranslationalState* __restrict__ initial, Result* results,
                                 long long count) {
  const long long i = blockIdx.x * static_cast<long long>(blockDim.x) + threadIdx.x;
  if (i >= count) return;
  NullObserver observer;
  results[i] = propagate(rhs, settings, initial[i], observer);
}

struct DeviceFree {
  void operator()(void* p) const { cudaFree(p); }
};

template <class T>
std::unique_ptr<T, DeviceFree> device_alloc(size_t count) {
  void* p = nullptr;
  EGLIDER_CUDA_CHECK(cudaMalloc(&p, count * sizeof(T)));
  return std::unique_ptr<T, DeviceFree>(static_cast<T*>(p));
}

}  // namespace

bool find_gpu_device(GpuDevice* device) {
  int count = 0;
  if (cudaGetDeviceCount(&count) != cudaSuccess || count == 0) {
    cudaGetLastError();  // clear the sticky "no device" status
    return false;
  }
  cudaDeviceProp prop{};
  EGLIDER_CUDA_CHECK(cudaGetDeviceProperties(&prop, 0));
  *device = {0, prop.name, prop.major, prop.minor};
  return true;
}

std::vector<Result> propagate_batch_gpu(const DynamicsModel& model, const UniformField& field,
                                        const PropagationSettings& settings,
                                        const std::vector<TranslationalState>& initial_states) {
  const long long count = static_cast<long long>(initial_states.size());
  std::vector<Result> results(initial_states.size());
  if (count == 0) return results;
  auto d_initial = device_alloc<TranslationalState>(initial_states.size());
  auto d_results = device_alloc<Result>(initial_states.size());
  EGLIDER_CUDA_CHECK(cudaMemcpy(d_initial.get(), initial_states.data(),
                                initial_states.size() * sizeof(TranslationalState),
                                cudaMemcpyHostToDevice));
  // Zeroed so struct padding and unused event fields never reach the host uninitialised.
  EGLIDER_CUDA_CHECK(cudaMemset(d_results.get(), 0, results.size() * sizeof(Result)));
  const int block = 128;
  const long long grid = (count + block - 1) / block;
  propagate_kernel<<<static_cast<unsigned>(grid), block>>>(
      TranslationalRhs<UniformField>{model, field}, settings, d_initial.get(), d_results.get(),
      count);
  EGLIDER_CUDA_CHECK(cudaGetLastError());
  EGLIDER_CUDA_CHECK(cudaDeviceSynchronize());
  EGLIDER_CUDA_CHECK(cudaMemcpy(results.data(), d_results.get(), results.size() * sizeof(Result),
                                cudaMemcpyDeviceToHost));
  return results;
}

}  // namespace eglider
