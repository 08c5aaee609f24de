#pragma once
// Every field type a campaign can run on, as the one host-side sum type the factories return and
// the backends dispatch on once per run (never per sample): each alternative is a compile-time
// field type of its own kernels.
#include <variant>

#include "kernels/fields/analytic_fields.h"
#include "kernels/fields/grid_field.h"
#include "kernels/fields/tricubic_grid_field.h"

namespace eglider {

using FieldSampler = std::variant<NoField, UniformField, GridField, TricubicGridField>;

// The grid behind a gridded sampler, whichever interpolation samples it; null for analytic ones.
inline const GridGeometry* sampler_grid(const FieldSampler& sampler) {
  if (const auto* grid = std::get_if<GridField>(&sampler))
    return &grid->geometry;
  if (const auto* grid = std::get_if<TricubicGridField>(&sampler))
    return &grid->geometry;
  return nullptr;
}

}  // namespace eglider
