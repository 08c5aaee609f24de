#include <stdexcept>
#include <vector>

#include "kernels/gpu/cuda_check.h"
#include "kernels/gpu/device_buffer.cuh"
#include "kernels/gpu/texture_field.cuh"

namespace eglider {

DeviceTexture::DeviceTexture(const GridField& field, TextureMode mode) {
  const GridGeometry& g = field.geometry;
  const size_t count = static_cast<size_t>(g.nodes[0]) * g.nodes[1] * g.nodes[2];
  std::vector<float4> texels(count);
  for (size_t n = 0; n < count; ++n) {
    const double* v = field.nodes + 4 * n;
    texels[n] = make_float4(static_cast<float>(v[0]), static_cast<float>(v[1]),
                            static_cast<float>(v[2]), static_cast<float>(v[3]));
  }
  const cudaChannelFormatDesc format = cudaCreateChannelDesc<float4>();
  const cudaExtent extent = make_cudaExtent(g.nodes[0], g.nodes[1], g.nodes[2]);
  EGLIDER_CUDA_CHECK(cudaMalloc3DArray(&array_, &format, extent));
  cudaMemcpy3DParms copy{};
  copy.srcPtr =
      make_cudaPitchedPtr(texels.data(), g.nodes[0] * sizeof(float4), g.nodes[0], g.nodes[1]);
  copy.dstArray = array_;
  copy.extent = extent;
  copy.kind = cudaMemcpyHostToDevice;
  EGLIDER_CUDA_CHECK(cudaMemcpy3D(&copy));

  cudaResourceDesc resource{};
  resource.resType = cudaResourceTypeArray;
  resource.res.array.array = array_;
  cudaTextureDesc texture{};
  for (auto& address : texture.addressMode)
    address = cudaAddressModeClamp;
  texture.filterMode =
      mode == TextureMode::kHardwareLinear ? cudaFilterModeLinear : cudaFilterModePoint;
  texture.readMode = cudaReadModeElementType;
  texture.normalizedCoords = 0;
  sampler_ = {g, 0, mode, field.scale};
  EGLIDER_CUDA_CHECK(cudaCreateTextureObject(&sampler_.texture, &resource, &texture, nullptr));
}

DeviceTexture::~DeviceTexture() {
  // Destructors must not throw; a failure here means the context is already gone.
  if (sampler_.texture)
    cudaDestroyTextureObject(sampler_.texture);
  if (array_)
    cudaFreeArray(array_);
}

namespace {

__global__ void sample_kernel(TextureField field, const Vec3* points, FieldGradientSample* out,
                              int count) {
  const int i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i < count)
    out[i] = field.sample_with_gradient(points[i]);
}

// Walk w visits points[n * walks + w] for n = 0, 1, ... in order, so the cached sampler keeps its
// cell from one point to the next as a propagating sample does.
__global__ void walk_kernel(TextureField field, bool cell_cached, const Vec3* points,
                            FieldSample* out, int walks, int length) {
  const int w = blockIdx.x * blockDim.x + threadIdx.x;
  if (w >= walks)
    return;
  const CellCachedTextureField cached{field, {}};
  for (int n = 0; n < length; ++n) {
    const long long i = static_cast<long long>(n) * walks + w;
    out[i] = cell_cached ? cached.sample(points[i]) : field.sample(points[i]);
  }
}

}  // namespace

std::vector<FieldSample> sample_walks_gpu(const GridField& field, bool cell_cached,
                                          const std::vector<Vec3>& points_ric_m, int walks) {
  if (points_ric_m.empty() || walks <= 0 || points_ric_m.size() % walks != 0)
    throw std::invalid_argument("sample_walks_gpu: points must be a whole number of walks");
  const DeviceTexture texture(field, TextureMode::kPrecise);
  const auto d_points = device_copy_of(points_ric_m);
  const auto d_out = device_zeros<FieldSample>(points_ric_m.size());
  const int length = static_cast<int>(points_ric_m.size() / walks);
  walk_kernel<<<(walks + 127) / 128, 128>>>(texture.sampler(), cell_cached, d_points.get(),
                                            d_out.get(), walks, length);
  EGLIDER_CUDA_CHECK(cudaGetLastError());
  return host_copy_of(d_out, points_ric_m.size());
}

std::vector<FieldGradientSample> sample_field_gpu(const GridField& field, TextureMode mode,
                                                  const std::vector<Vec3>& points_ric_m) {
  if (points_ric_m.empty())
    return {};
  const DeviceTexture texture(field, mode);
  const auto d_points = device_copy_of(points_ric_m);
  const auto d_out = device_zeros<FieldGradientSample>(points_ric_m.size());
  const int count = static_cast<int>(points_ric_m.size());
  sample_kernel<<<(count + 127) / 128, 128>>>(texture.sampler(), d_points.get(), d_out.get(),
                                              count);
  EGLIDER_CUDA_CHECK(cudaGetLastError());
  return host_copy_of(d_out, points_ric_m.size());
}

}  // namespace eglider
