#pragma once
// Owning device allocations: freed on every path out of a function, exceptions included.
#include <cuda_runtime.h>

#include <memory>
#include <vector>

#include "kernels/gpu/cuda_check.h"

namespace eglider {

struct DeviceFree {
  void operator()(void* p) const { cudaFree(p); }
};

template <class T>
using DeviceBuffer = std::unique_ptr<T[], DeviceFree>;

template <class T>
DeviceBuffer<T> device_alloc(size_t count) {
  void* p = nullptr;
  EGLIDER_CUDA_CHECK(cudaMalloc(&p, count * sizeof(T)));
  return DeviceBuffer<T>(static_cast<T*>(p));
}

template <class T>
DeviceBuffer<T> device_copy_of(const std::vector<T>& host) {
  DeviceBuffer<T> buffer = device_alloc<T>(host.size());
  EGLIDER_CUDA_CHECK(
      cudaMemcpy(buffer.get(), host.data(), host.size() * sizeof(T), cudaMemcpyHostToDevice));
  return buffer;
}

template <class T>
DeviceBuffer<T> device_copy_of(const T* host, size_t count) {
  DeviceBuffer<T> buffer = device_alloc<T>(count);
  EGLIDER_CUDA_CHECK(cudaMemcpy(buffer.get(), host, count * sizeof(T), cudaMemcpyHostToDevice));
  return buffer;
}

// Zero-filled, so struct padding never reaches the host uninitialised.
template <class T>
DeviceBuffer<T> device_zeros(size_t count) {
  DeviceBuffer<T> buffer = device_alloc<T>(count);
  EGLIDER_CUDA_CHECK(cudaMemset(buffer.get(), 0, count * sizeof(T)));
  return buffer;
}

template <class T>
std::vector<T> host_copy_of(const DeviceBuffer<T>& device, size_t count) {
  std::vector<T> host(count);
  EGLIDER_CUDA_CHECK(
      cudaMemcpy(host.data(), device.get(), count * sizeof(T), cudaMemcpyDeviceToHost));
  return host;
}

}  // namespace eglider
