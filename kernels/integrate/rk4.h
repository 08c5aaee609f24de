#pragma once
// Classical fourth-order Runge-Kutta step, and the cubic Hermite interpolant used as its dense
// output for event location (third order: adequate at the small fixed steps RK4 runs with).
#include "kernels/physics/hd.h"
#include "kernels/physics/state.h"

namespace eglider {

// k1 = f(t, y) is passed in: the propagator evaluates it once per step and reuses it as the
// end-point slope of the previous step's interpolant.
template <class Rhs, int N>
EGLIDER_HD StateVector<N> rk4_step(const Rhs& f, double t, const StateVector<N>& y,
                                   const StateVector<N>& k1, double h) {
  const StateVector<N>* k1p[1] = {&k1};
  const StateVector<N> k2 = f(t + 0.5 * h, rk_combine(y, h, {0.5}, k1p));
  const StateVector<N>* k2p[1] = {&k2};
  const StateVector<N> k3 = f(t + 0.5 * h, rk_combine(y, h, {0.5}, k2p));
  const StateVector<N>* k3p[1] = {&k3};
  const StateVector<N> k4 = f(t + h, rk_combine(y, h, {1.0}, k3p));
  const StateVector<N>* all[4] = {&k1, &k2, &k3, &k4};
  return rk_combine(y, h, {1.0 / 6.0, 1.0 / 3.0, 1.0 / 3.0, 1.0 / 6.0}, all);
}

// State at t0 + theta h (0 <= theta <= 1) from the end points and their slopes.
template <int N>
EGLIDER_HD StateVector<N> hermite_interpolate(const StateVector<N>& y0, const StateVector<N>& f0,
                                              const StateVector<N>& y1, const StateVector<N>& f1,
                                              double h, double theta) {
  const double t2 = theta * theta;
  const double t3 = t2 * theta;
  const double h00 = 2.0 * t3 - 3.0 * t2 + 1.0;
  const double h10 = t3 - 2.0 * t2 + theta;
  const double h01 = -2.0 * t3 + 3.0 * t2;
  const double h11 = t3 - t2;
  StateVector<N> out;
  for (int j = 0; j < N; ++j)
    out.y[j] = h00 * y0.y[j] + h10 * h * f0.y[j] + h01 * y1.y[j] + h11 * h * f1.y[j];
  return out;
}

}  // namespace eglider
