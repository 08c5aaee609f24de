// The zero-velocity map on the GPU: one thread per pixel through potential_map_pixel, the CPU's
// function. This file is compiled with --fmad=false (CMakeLists.txt) so that the device does the
// same rounding as the host and the two maps agree to a few ulp.
#include "kernels/gpu/cuda_check.h"
#include "kernels/gpu/device_buffer.cuh"
#include "kernels/gpu/potential_map.h"

namespace eglider {
namespace {

template <class Field>
__global__ void potential_map_kernel(DynamicsModel model, Field field, double impact_radius_m,
                                     MapPlaneAxes plane, const double* __restrict__ axis0_m,
                                     const double* __restrict__ axis1_m, int columns, int rows,
                                     double* potential, unsigned char* flags) {
  const int i = blockIdx.x * blockDim.x + threadIdx.x;
  const int j = blockIdx.y * blockDim.y + threadIdx.y;
  if (i >= columns || j >= rows)
    return;
  // The GPU map is the point mass's only: the sphere alone bounds the body.
  const MapPixel pixel = potential_map_pixel(model, field, impact_radius_m, 0.0,
                                             plane_point_m(plane, axis0_m[i], axis1_m[j]));
  const long long index = static_cast<long long>(j) * columns + i;
  potential[index] = pixel.potential_m2_s2;
  flags[index] = pixel.flag;
}

// Owns a pair of CUDA events; destroyed on every path out.
class EventPair {
 public:
  EventPair() {
    EGLIDER_CUDA_CHECK(cudaEventCreate(&start_));
    const cudaError_t status = cudaEventCreate(&stop_);
    if (status != cudaSuccess)
      cudaEventDestroy(start_);
    EGLIDER_CUDA_CHECK(status);
  }
  ~EventPair() {
    cudaEventDestroy(start_);
    cudaEventDestroy(stop_);
  }
  EventPair(const EventPair&) = delete;
  EventPair& operator=(const EventPair&) = delete;
  cudaEvent_t start() const { return start_; }
  cudaEvent_t stop() const { return stop_; }

 private:
  cudaEvent_t start_ = nullptr;
  cudaEvent_t stop_ = nullptr;
};

template <class Field>
GpuPotentialMap launch(const DynamicsModel& model, const Field& field, double impact_radius_m,
                       const MapPlaneAxes& plane, const std::vector<double>& axis0_m,
                       const std::vector<double>& axis1_m) {
  const int columns = static_cast<int>(axis0_m.size());
  const int rows = static_cast<int>(axis1_m.size());
  const size_t pixels = static_cast<size_t>(columns) * rows;
  GpuPotentialMap map{{}, {}, 0.0};
  if (pixels == 0)
    return map;
  const auto d_axis0 = device_copy_of(axis0_m);
  const auto d_axis1 = device_copy_of(axis1_m);
  const auto d_potential = device_zeros<double>(pixels);
  const auto d_flags = device_zeros<unsigned char>(pixels);
  const dim3 block(32, 8);
  const dim3 grid((columns + block.x - 1) / block.x, (rows + block.y - 1) / block.y);
  const EventPair events;
  EGLIDER_CUDA_CHECK(cudaEventRecord(events.start()));
  potential_map_kernel<<<grid, block>>>(model, field, impact_radius_m, plane, d_axis0.get(),
                                        d_axis1.get(), columns, rows, d_potential.get(),
                                        d_flags.get());
  EGLIDER_CUDA_CHECK(cudaGetLastError());
  EGLIDER_CUDA_CHECK(cudaEventRecord(events.stop()));
  EGLIDER_CUDA_CHECK(cudaEventSynchronize(events.stop()));
  float elapsed_ms = 0.0f;
  EGLIDER_CUDA_CHECK(cudaEventElapsedTime(&elapsed_ms, events.start(), events.stop()));
  map.potential_m2_s2 = host_copy_of(d_potential, pixels);
  map.flags = host_copy_of(d_flags, pixels);
  map.kernel_ms = elapsed_ms;
  return map;
}

}  // namespace

GpuPotentialMap potential_map_gpu(const DynamicsModel& model, const NoField& field,
                                  double impact_radius_m, const MapPlaneAxes& plane,
                                  const std::vector<double>& axis0_m,
                                  const std::vector<double>& axis1_m) {
  return launch(model, field, impact_radius_m, plane, axis0_m, axis1_m);
}

GpuPotentialMap potential_map_gpu(const DynamicsModel& model, const UniformField& field,
                                  double impact_radius_m, const MapPlaneAxes& plane,
                                  const std::vector<double>& axis0_m,
                                  const std::vector<double>& axis1_m) {
  return launch(model, field, impact_radius_m, plane, axis0_m, axis1_m);
}

namespace {

// The FP64 array a gridded sampler reads, and the sampler over another copy of it.
struct StoredArray {
  const double* values;
  size_t count;
};
StoredArray stored_array(const GridField& f) {
  return {f.nodes, 4ull * f.geometry.nodes[0] * f.geometry.nodes[1] * f.geometry.nodes[2]};
}
StoredArray stored_array(const TricubicGridField& f) {
  return {f.node_values, static_cast<size_t>(tricubic_value_count(f.geometry))};
}
GridField over(GridField f, const double* values) {
  f.nodes = values;
  return f;
}
TricubicGridField over(TricubicGridField f, const double* values) {
  f.node_values = values;
  return f;
}

// Both gridded samplers over a device copy of their FP64 array.
template <class Gridded>
GpuPotentialMap launch_gridded(const DynamicsModel& model, const Gridded& field,
                               double impact_radius_m, const MapPlaneAxes& plane,
                               const std::vector<double>& axis0_m,
                               const std::vector<double>& axis1_m) {
  const StoredArray host = stored_array(field);
  const auto device = device_alloc<double>(host.count);
  EGLIDER_CUDA_CHECK(
      cudaMemcpy(device.get(), host.values, host.count * sizeof(double), cudaMemcpyHostToDevice));
  return launch(model, over(field, device.get()), impact_radius_m, plane, axis0_m, axis1_m);
}

}  // namespace

GpuPotentialMap potential_map_gpu(const DynamicsModel& model, const GridField& field,
                                  double impact_radius_m, const MapPlaneAxes& plane,
                                  const std::vector<double>& axis0_m,
                                  const std::vector<double>& axis1_m) {
  return launch_gridded(model, field, impact_radius_m, plane, axis0_m, axis1_m);
}

GpuPotentialMap potential_map_gpu(const DynamicsModel& model, const TricubicGridField& field,
                                  double impact_radius_m, const MapPlaneAxes& plane,
                                  const std::vector<double>& axis0_m,
                                  const std::vector<double>& axis1_m) {
  return launch_gridded(model, field, impact_radius_m, plane, axis0_m, axis1_m);
}

}  // namespace eglider
