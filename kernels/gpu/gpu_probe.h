#pragma once
// Is there a GPU to run on? Answered by every build, with or without the CUDA backend, so the
// engine and the analyses ask it the same way and CPU-only builds need no #ifdef to ask.
#include <string>

namespace eglider {

struct GpuDevice {
  int index;
  std::string name;
  int compute_capability_major;
  int compute_capability_minor;
};

// The first CUDA device, or nothing (no driver, no device, no CUDA backend) without throwing.
bool find_gpu_device(GpuDevice* device);

// True when this build has the CUDA backend and a device is present; `name` gets its name.
bool gpu_backend_available(std::string* name);

}  // namespace eglider
