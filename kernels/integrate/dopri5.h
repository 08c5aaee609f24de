#pragma once
// Dormand-Prince 5(4) with FSAL, Hairer's error norm and step control, and the fourth-order
// continuous extension of Hairer, Norsett & Wanner (Solving ODEs I, II.6; the DOPRI5 code).
#include <cmath>

#include "kernels/physics/hd.h"
#include "kernels/physics/state.h"

namespace eglider {

template <int N>
struct Dopri5Trial {
  StateVector<N> y1;
  StateVector<N> k7;     // f(t + h, y1): the next step's k1 (FSAL)
  StateVector<N> dense;  // h * sum d_i k_i, the last coefficient of the continuous extension
  double error_norm;     // <= 1: accept
};

template <class Rhs, int N>
EGLIDER_HD Dopri5Trial<N> dopri5_trial(const Rhs& f, double t, const StateVector<N>& y,
                                       const StateVector<N>& k1, double h, double rtol,
                                       double atol) {
  using S = StateVector<N>;
  const S* p1[1] = {&k1};
  const S k2 = f(t + h / 5.0, rk_combine(y, h, {1.0 / 5.0}, p1));
  const S* p2[2] = {&k1, &k2};
  const S k3 = f(t + 3.0 * h / 10.0, rk_combine(y, h, {3.0 / 40.0, 9.0 / 40.0}, p2));
  const S* p3[3] = {&k1, &k2, &k3};
  const S k4 = f(t + 4.0 * h / 5.0, rk_combine(y, h, {44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0}, p3));
  const S* p4[4] = {&k1, &k2, &k3, &k4};
  const S k5 =
      f(t + 8.0 * h / 9.0,
        rk_combine(y, h, {19372.0 / 6561.0, -25360.0 / 2187.0, 64448.0 / 6561.0, -212.0 / 729.0},
                   p4));
  const S* p5[5] = {&k1, &k2, &k3, &k4, &k5};
  const S k6 = f(t + h, rk_combine(y, h,
                                   {9017.0 / 3168.0, -355.0 / 33.0, 46732.0 / 5247.0, 49.0 / 176.0,
                                    -5103.0 / 18656.0},
                                   p5));
  const S* p6[5] = {&k1, &k3, &k4, &k5, &k6};
  Dopri5Trial<N> trial;
  trial.y1 = rk_combine(
      y, h, {35.0 / 384.0, 500.0 / 1113.0, 125.0 / 192.0, -2187.0 / 6784.0, 11.0 / 84.0}, p6);
  trial.k7 = f(t + h, trial.y1);

  // Difference between the 5th- and 4th-order solutions, e_i = b_i - b*_i.
  const double e1 = 71.0 / 57600.0, e3 = -71.0 / 16695.0, e4 = 71.0 / 1920.0,
               e5 = -17253.0 / 339200.0, e6 = 22.0 / 525.0, e7 = -1.0 / 40.0;
  const double d1 = -12715105075.0 / 11282082432.0, d3 = 87487479700.0 / 32700410799.0,
               d4 = -10690763975.0 / 1880347072.0, d5 = 701980252875.0 / 199316789632.0,
               d6 = -1453857185.0 / 822651844.0, d7 = 69997945.0 / 29380423.0;
  double sum_sq = 0.0;
  for (int j = 0; j < N; ++j) {
    const double err = h * (e1 * k1.y[j] + e3 * k3.y[j] + e4 * k4.y[j] + e5 * k5.y[j] +
                            e6 * k6.y[j] + e7 * trial.k7.y[j]);
    const double scale = atol + rtol * std::fmax(std::fabs(y.y[j]), std::fabs(trial.y1.y[j]));
    sum_sq += (err / scale) * (err / scale);
    trial.dense.y[j] = h * (d1 * k1.y[j] + d3 * k3.y[j] + d4 * k4.y[j] + d5 * k5.y[j] +
                            d6 * k6.y[j] + d7 * trial.k7.y[j]);
  }
  trial.error_norm = std::sqrt(sum_sq / N);
  return trial;
}

// Continuous extension at t0 + theta h (0 <= theta <= 1), fourth order.
template <int N>
EGLIDER_HD StateVector<N> dopri5_interpolate(const StateVector<N>& y0, const StateVector<N>& k1,
                                             const Dopri5Trial<N>& step, double h, double theta) {
  const double one_minus = 1.0 - theta;
  StateVector<N> out;
  for (int j = 0; j < N; ++j) {
    const double diff = step.y1.y[j] - y0.y[j];
    const double bspl = h * k1.y[j] - diff;
    const double c4 = diff - h * step.k7.y[j] - bspl;
    out.y[j] =
        y0.y[j] + theta * (diff + one_minus * (bspl + theta * (c4 + one_minus * step.dense.y[j])));
  }
  return out;
}

// Hairer's step-size factor with safety 0.9, bounded to [0.2, 5] (1 after a rejection).
EGLIDER_HD double dopri5_step_factor(double error_norm, bool after_rejection) {
  const double max_factor = after_rejection ? 1.0 : 5.0;
  if (error_norm == 0.0)
    return max_factor;
  const double factor = 0.9 * std::pow(error_norm, -0.2);
  return std::fmin(max_factor, std::fmax(0.2, factor));
}

}  // namespace eglider
