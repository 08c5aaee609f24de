#pragma once
// Host interface of the CUDA backend; includes no CUDA headers so g++ translation units can use it.
#include <string>
#include <vector>

#include "kernels/fields/analytic_fields.h"
#include "kernels/fields/grid_field.h"
#include "kernels/gpu/gpu_field.h"
#include "kernels/gpu/gpu_probe.h"
#include "kernels/physics/dynamics.h"
#include "kernels/propagate.h"

namespace eglider {

// Propagates every initial state with the shared loop body, one thread per state.
std::vector<PropagationResult<kTranslationalStateSize>> propagate_batch_gpu(
    const DynamicsModel& model, const UniformField& field, const PropagationSettings& settings,
    const std::vector<TranslationalState>& initial_states);

// The same through a gridded field bound to a texture (see gpu_field.h for the modes).
std::vector<PropagationResult<kTranslationalStateSize>> propagate_batch_gpu(
    const DynamicsModel& model, const GridField& field, TextureMode mode,
    const PropagationSettings& settings, const std::vector<TranslationalState>& initial_states);

}  // namespace eglider
