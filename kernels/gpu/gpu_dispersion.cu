#include "kernels/dispersion/draw_sample.h"
#include "kernels/gpu/cuda_check.h"
#include "kernels/gpu/device_buffer.cuh"
#include "kernels/gpu/gpu_dispersion.h"

namespace eglider {
namespace {

// The plan (about 5 KB) is read from global memory rather than passed as a kernel parameter,
// which keeps it clear of the 4 KB parameter limit of older toolkits.
__global__ void draw_samples_kernel(const DispersionPlan* __restrict__ plan, long long first,
                                    long long count, SampleDraws* out) {
  const long long i = blockIdx.x * static_cast<long long>(blockDim.x) + threadIdx.x;
  if (i >= count)
    return;
  draw_sample(*plan, first + i, &out[i]);
}

}  // namespace

std::vector<SampleDraws> draw_samples_gpu(const DispersionPlan& plan, long long first,
                                          long long count) {
  if (count <= 0)
    return {};
  const size_t n = static_cast<size_t>(count);
  const auto d_plan = device_copy_of(std::vector<DispersionPlan>{plan});
  const auto d_out = device_zeros<SampleDraws>(n);
  const int block = 128;
  const size_t grid = (n + block - 1) / block;
  draw_samples_kernel<<<static_cast<unsigned>(grid), block>>>(d_plan.get(), first, count,
                                                              d_out.get());
  EGLIDER_CUDA_CHECK(cudaGetLastError());
  EGLIDER_CUDA_CHECK(cudaDeviceSynchronize());
  return host_copy_of(d_out, n);
}

}  // namespace eglider
