#include "host/engine/backend_choice.h"

#include "host/base/errors.h"
#include "kernels/gpu/gpu_probe.h"

namespace eglider {

bool use_gpu_backend(BackendChoice choice, std::string* device) {
  const bool available = choice != BackendChoice::kCpu && gpu_backend_available(device);
  if (choice == BackendChoice::kGpu && !available) {
    throw InputError(
        "--backend gpu: no CUDA device is available (or this build has no CUDA backend); use "
        "--backend cpu or auto");
  }
  return available;
}

}  // namespace eglider
