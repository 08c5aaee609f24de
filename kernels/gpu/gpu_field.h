#pragma once
// Host interface of the GPU field path: a gridded field bound to a 3-D texture of float4
// {E_x, E_y, E_z, phi}. Includes no CUDA headers.
#include <vector>

#include "kernels/fields/grid_field.h"
#include "kernels/fields/trilinear.h"

namespace eglider {

enum class TextureMode : int {
  kPrecise = 0,         // point fetches of the 8 corners, trilinear weights in FP64 (default)
  kHardwareLinear = 1,  // the texture unit's trilinear filter: fast, 8-bit fractional weights
};

// Inline: CPU-only builds name the mode too (eglider compare's output).
inline const char* texture_mode_name(TextureMode mode) {
  return mode == TextureMode::kHardwareLinear ? "hardware-linear" : "precise";
}

// Samples `field` (precise texture) along `walks` paths, one GPU thread each, walk w visiting
// points[n * walks + w] in order: with the kernels' cell cache or without (tests).
std::vector<FieldSample> sample_walks_gpu(const GridField& field, bool cell_cached,
                                          const std::vector<Vec3>& points_ric_m, int walks);

// Samples `field` at RIC points on the GPU through the texture path (tests, error measurement).
std::vector<FieldGradientSample> sample_field_gpu(const GridField& field, TextureMode mode,
                                                  const std::vector<Vec3>& points_ric_m);

}  // namespace eglider
