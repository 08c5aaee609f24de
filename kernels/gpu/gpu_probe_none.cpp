// The probe of a build without the CUDA backend: never a GPU.
#include "kernels/gpu/gpu_probe.h"

namespace eglider {

bool find_gpu_device(GpuDevice*) {
  return false;
}

bool gpu_backend_available(std::string*) {
  return false;
}

}  // namespace eglider
