// Boost.Odeint + Thrust ensemble peer; see odeint_thrust.h.
#include <thrust/copy.h>
#include <thrust/device_vector.h>
#include <thrust/for_each.h>
#include <thrust/host_vector.h>
#include <thrust/iterator/zip_iterator.h>
#include <thrust/tuple.h>
#include <thrust/version.h>

// Boost 1.74's odeint specialises its algebra/operations dispatchers and resize traits for
// thrust::device_vector and, under THRUST_VERSION >= 100600, again for thrust::cuda::vector (and
// the cpp/omp/tbb vectors). In Thrust 2 and later (CUDA 12/13's CCCL) thrust::cuda::vector IS
// device_vector's type, so the second block is a redefinition. Hiding that block while the odeint
// headers are read keeps the device_vector specialisations, the ones this peer uses; Thrust
// itself is already included above with its real version.
#pragma push_macro("THRUST_VERSION")
#undef THRUST_VERSION
#define THRUST_VERSION 100500
#include <boost/numeric/odeint/external/thrust/thrust.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta4.hpp>
#pragma pop_macro("THRUST_VERSION")

#include <cuda_runtime.h>

#include <algorithm>

#include "bench/peers/odeint_thrust.h"
#include "kernels/gpu/cuda_check.h"
#include "kernels/gpu/texture_field.cuh"

namespace eglider::bench {

namespace {

using value_type = double;
using state_type = thrust::device_vector<value_type>;
using stepper_type =
    boost::numeric::odeint::runge_kutta4<state_type, value_type, state_type, value_type,
                                         boost::numeric::odeint::thrust_algebra,
                                         boost::numeric::odeint::thrust_operations>;

// One sample's slice of the zip: components 0-5 of x, then of dxdt.
template <class Field>
struct RhsFunctor {
  TranslationalRhs<Field, PointMassGravity> rhs;
  value_type t;

  template <class Tuple>
  __host__ __device__ void operator()(Tuple v) const {
    using thrust::get;
    const TranslationalState s{{get<0>(v), get<1>(v), get<2>(v), get<3>(v), get<4>(v), get<5>(v)}};
    const TranslationalState d = rhs(t, s);
    get<6>(v) = d.y[0];
    get<7>(v) = d.y[1];
    get<8>(v) = d.y[2];
    get<9>(v) = d.y[3];
    get<10>(v) = d.y[4];
    get<11>(v) = d.y[5];
  }
};

template <class Field>
struct EnsembleSystem {
  long long n;
  TranslationalRhs<Field, PointMassGravity> rhs;

  void operator()(const state_type& x, state_type& dxdt, value_type t) const {
    const auto begin = thrust::make_zip_iterator(thrust::make_tuple(
        x.begin(), x.begin() + n, x.begin() + 2 * n, x.begin() + 3 * n, x.begin() + 4 * n,
        x.begin() + 5 * n, dxdt.begin(), dxdt.begin() + n, dxdt.begin() + 2 * n,
        dxdt.begin() + 3 * n, dxdt.begin() + 4 * n, dxdt.begin() + 5 * n));
    thrust::for_each(begin, begin + n, RhsFunctor<Field>{rhs, t});
  }
};

class Events {
 public:
  Events() {
    EGLIDER_CUDA_CHECK(cudaEventCreate(&start_));
    EGLIDER_CUDA_CHECK(cudaEventCreate(&stop_));
  }
  ~Events() {
    cudaEventDestroy(start_);
    cudaEventDestroy(stop_);
  }
  Events(const Events&) = delete;
  Events& operator=(const Events&) = delete;
  cudaEvent_t start() const { return start_; }
  cudaEvent_t stop() const { return stop_; }

 private:
  cudaEvent_t start_ = nullptr, stop_ = nullptr;
};

template <class Field>
OdeintRunStats run(const DynamicsModel& model, const Field& field,
                   const TranslationalState* initial, long long n, double dt, long long steps,
                   int warmup, int repeats, bool keep_final_states) {
  OdeintRunStats stats;
  const size_t count = static_cast<size_t>(n);
  thrust::host_vector<value_type> host(6 * count);
  for (size_t i = 0; i < count; ++i)
    for (int c = 0; c < 6; ++c)
      host[c * count + i] = initial[i].y[c];
  const state_type x0 = host;
  state_type x(6 * count);
  const EnsembleSystem<Field> system{n, TranslationalRhs<Field, PointMassGravity>{model, field}};
  stepper_type stepper;
  const auto integrate = [&](long long step_count) {
    thrust::copy(x0.begin(), x0.end(), x.begin());
    value_type t = 0.0;
    for (long long s = 0; s < step_count; ++s) {
      stepper.do_step(system, x, t, dt);
      t += dt;
    }
  };
  // The warm-up loads the kernels and sizes the stepper's four stage vectors and its temporary;
  // ten steps do that (a full-length warm-up would double the cost of the largest N).
  for (int w = 0; w < warmup; ++w)
    integrate(std::min<long long>(steps, 10));
  EGLIDER_CUDA_CHECK(cudaDeviceSynchronize());
  const Events events;
  for (int r = 0; r < repeats; ++r) {
    thrust::copy(x0.begin(), x0.end(), x.begin());
    EGLIDER_CUDA_CHECK(cudaDeviceSynchronize());
    EGLIDER_CUDA_CHECK(cudaEventRecord(events.start()));
    value_type t = 0.0;
    for (long long s = 0; s < steps; ++s) {
      stepper.do_step(system, x, t, dt);
      t += dt;
    }
    EGLIDER_CUDA_CHECK(cudaEventRecord(events.stop()));
    EGLIDER_CUDA_CHECK(cudaEventSynchronize(events.stop()));
    EGLIDER_CUDA_CHECK(cudaGetLastError());
    float ms = 0.0f;
    EGLIDER_CUDA_CHECK(cudaEventElapsedTime(&ms, events.start(), events.stop()));
    stats.times_s.push_back(ms * 1e-3);
  }
  if (repeats == 0)
    integrate(steps);
  // x, x0, and the stepper's dxdt, dxt, dxm, dxh, x_tmp: 7 vectors of 6 doubles per sample.
  stats.device_bytes_per_sample = 7 * 6 * static_cast<long long>(sizeof(value_type));
  if (keep_final_states) {
    const thrust::host_vector<value_type> out = x;
    stats.final_states.resize(count);
    for (size_t i = 0; i < count; ++i)
      for (int c = 0; c < 6; ++c)
        stats.final_states[i].y[c] = out[c * count + i];
  }
  return stats;
}

}  // namespace

bool odeint_peer_built() {
  return true;
}

OdeintRunStats run_odeint_rk4(const DynamicsModel& model, const UniformField* uniform,
                              const GridField* grid, const TranslationalState* initial, long long n,
                              double dt, long long steps, int warmup, int repeats,
                              bool keep_final_states) {
  if (uniform)
    return run(model, *uniform, initial, n, dt, steps, warmup, repeats, keep_final_states);
  const DeviceTexture texture(*grid, TextureMode::kPrecise);
  return run(model, texture.sampler(), initial, n, dt, steps, warmup, repeats, keep_final_states);
}

}  // namespace eglider::bench
