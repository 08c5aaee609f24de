#pragma once
// Device-side field sampler over a texture object; same sample / sample_with_gradient /
// domain_distance_m interface as GridField, so TranslationalRhs<TextureField> is the shared
// dynamics with the field read through the texture unit.
#include <cuda_runtime.h>

#include "kernels/fields/cell_cache.h"
#include "kernels/fields/grid_geometry.h"
#include "kernels/fields/trilinear.h"
#include "kernels/gpu/gpu_field.h"

namespace eglider {

struct TexturePointFetch {
  cudaTextureObject_t texture;
  // Unnormalised coordinates address texel centres at +0.5.
  EGLIDER_HD NodeValue operator()(int i, int j, int k) const {
#ifdef __CUDA_ARCH__
    const float4 v = tex3D<float4>(texture, i + 0.5f, j + 0.5f, k + 0.5f);
    return {v.x, v.y, v.z, v.w};
#else
    return {0.0, 0.0, 0.0, 0.0};  // textures exist only on the device
#endif
  }
};

struct TextureField {
  GridGeometry geometry;
  cudaTextureObject_t texture;
  TextureMode mode;
  double scale;

  EGLIDER_HD FieldSample sample(Vec3 r) const {
    return scaled_sample(mode == TextureMode::kHardwareLinear
                             ? hardware_sample(r)
                             : trilinear_sample(geometry, TexturePointFetch{texture}, r),
                         scale);
  }

  // The gradient always comes from the 8 corner values: the filtered fetch has no derivative.
  EGLIDER_HD FieldGradientSample sample_with_gradient(Vec3 r) const {
    FieldGradientSample s = trilinear_with_gradient(geometry, TexturePointFetch{texture}, r);
    if (mode == TextureMode::kHardwareLinear)
      s.value = hardware_sample(r);
    return scaled_sample(s, scale);
  }

  EGLIDER_HD double domain_distance_m(Vec3 r) const {
    return eglider::domain_distance_m(geometry, mirror_into_domain(geometry, r).r_ric_m);
  }

 private:
  EGLIDER_HD FieldSample hardware_sample(Vec3 r) const {
    const MirroredPoint m = mirror_into_domain(geometry, r);
    const GridCell cell = locate_cell(geometry, m.r_ric_m);
    if (!cell.inside)
      return {{0.0, 0.0, 0.0}, 0.0, false};
#ifdef __CUDA_ARCH__
    const float4 v = tex3D<float4>(texture, static_cast<float>(cell.i + cell.fx + 0.5),
                                   static_cast<float>(cell.j + cell.fy + 0.5),
                                   static_cast<float>(cell.k + cell.fz + 0.5));
    return {{v.x, m.sign_y * v.y, m.sign_z * v.z}, v.w, true};
#else
    return {{0.0, 0.0, 0.0}, 0.0, true};
#endif
  }
};

EGLIDER_HD TextureField scaled(TextureField field, double factor) {
  field.scale *= factor;
  return field;
}

// The precise texture path with the sample's current cell held in registers (cell_cache.h): the
// Monte Carlo kernels' gridded field. Bit-identical to TextureField; one per thread, since the
// cache is the thread's own (mutable: the dynamics sample their field through a const RHS).
struct CellCachedTextureField {
  TextureField texture;
  mutable CellCache<TexturePointFetch, float> cache;

  EGLIDER_HD FieldSample sample(Vec3 r) const {
    if (texture.mode == TextureMode::kHardwareLinear)
      return texture.sample(r);
    return scaled_sample(cache.sample(texture.geometry, TexturePointFetch{texture.texture}, r),
                         texture.scale);
  }
  EGLIDER_HD FieldGradientSample sample_with_gradient(Vec3 r) const {
    return texture.sample_with_gradient(r);
  }
  EGLIDER_HD double domain_distance_m(Vec3 r) const { return texture.domain_distance_m(r); }
};

EGLIDER_HD CellCachedTextureField scaled(CellCachedTextureField field, double factor) {
  field.texture.scale *= factor;
  return field;
}

// Owns the CUDA array and texture object behind a TextureField.
class DeviceTexture {
 public:
  DeviceTexture(const GridField& field, TextureMode mode);
  ~DeviceTexture();
  DeviceTexture(const DeviceTexture&) = delete;
  DeviceTexture& operator=(const DeviceTexture&) = delete;

  TextureField sampler() const { return sampler_; }

 private:
  cudaArray_t array_ = nullptr;
  TextureField sampler_{};
};

}  // namespace eglider
