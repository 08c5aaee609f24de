// Runs the GPU test cases only when a CUDA device is present; exit 77 tells ctest "skipped".
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>

#include <cstdio>

#include "kernels/gpu/gpu_propagate.h"

int main(int argc, char* argv[]) {
  eglider::GpuDevice device{};
  if (!eglider::find_gpu_device(&device)) {
    std::printf("no CUDA device: GPU tests skipped\n");
    return 77;
  }
  std::printf("GPU tests on device %d: %s (sm_%d%d)\n", device.index, device.name.c_str(),
              device.compute_capability_major, device.compute_capability_minor);
  return Catch::Session().run(argc, argv);
}
