#include "kernels/gpu/gpu_probe.h"

#include <cuda_runtime.h>

#include "kernels/gpu/cuda_check.h"

namespace eglider {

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

bool gpu_backend_available(std::string* name) {
  GpuDevice device{};
  if (!find_gpu_device(&device))
    return false;
  *name = device.name;
  return true;
}

}  // namespace eglider
