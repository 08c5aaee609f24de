#pragma once
// The Boost.Odeint + Thrust peer of issue 7, in the documented odeint "thrust" ensemble pattern
// (boostorg/odeint examples/thrust/lorenz_parameters.cu, phase_oscillator_ensemble.cu): the whole
// ensemble is one ODE of size 6N held in one thrust::device_vector<double> (SoA: x of every
// sample, then y, ...), runge_kutta4 with thrust_algebra + thrust_operations at a fixed step,
// and the right-hand side is one thrust::for_each over a zip iterator of the 12 component
// ranges. The functor evaluates eglider's own TranslationalRhs (same physics, same constants,
// same field sampler), so the comparison isolates the integration structure: one kernel per RHS
// evaluation and per algebra operation, each streaming the ensemble through device memory,
// versus eglider's one thread per trajectory with the state in registers.
// Not part of the product: built into eglider_bench only.
#include <string>
#include <vector>

#include "kernels/fields/analytic_fields.h"
#include "kernels/fields/grid_field.h"
#include "kernels/physics/dynamics.h"
#include "kernels/physics/state.h"

namespace eglider::bench {

// False when the build had no Boost.Odeint headers (peers/odeint_missing.cpp).
bool odeint_peer_built();

struct OdeintRunStats {
  std::vector<double> times_s;  // CUDA events around the `steps` do_step calls
  std::vector<TranslationalState> final_states;
  long long device_bytes_per_sample = 0;  // state, 4 stage vectors, temp, saved initial state
};

// Exactly one of uniform / grid; a grid is sampled through eglider's texture in precise mode
// (8 point fetches + FP64 trilinear per RHS call, as eglider's W2(b)).
OdeintRunStats run_odeint_rk4(const DynamicsModel& model, const UniformField* uniform,
                              const GridField* grid, const TranslationalState* initial, long long n,
                              double dt, long long steps, int warmup, int repeats,
                              bool keep_final_states);

}  // namespace eglider::bench
