#pragma once
// Every CUDA runtime call goes through EGLIDER_CUDA_CHECK: a failure throws CudaError naming the
// call, the file and line, and the runtime's message.
#include <cuda_runtime.h>

#include <stdexcept>
#include <string>

namespace eglider {

class CudaError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

inline void cuda_check(cudaError_t status, const char* call, const char* file, int line) {
  if (status != cudaSuccess) {
    throw CudaError(std::string("CUDA error in ") + call + " at " + file + ":" +
                    std::to_string(line) + ": " + cudaGetErrorName(status) + " (" +
                    cudaGetErrorString(status) + ")");
  }
}

}  // namespace eglider

#define EGLIDER_CUDA_CHECK(call) ::eglider::cuda_check((call), #call, __FILE__, __LINE__)
