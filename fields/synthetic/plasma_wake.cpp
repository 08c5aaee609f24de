#include "fields/synthetic/plasma_wake.h"

#include <cmath>

namespace eglider {

PlasmaWake::PlasmaWake(const WakeShape& shape)
    : shape_(shape), tan_alpha_(std::tan(shape.cone_half_angle_rad)) {}

FieldPointValue PlasmaWake::evaluate(Vec3 r_ric_m) const {
  const double x = r_ric_m.x, R = shape_.body_radius_m, L = shape_.length_m;
  if (shape_.depth_V == 0.0 || x <= 0.0 || x >= L)
    return {{0.0, 0.0, 0.0}, 0.0};
  const double rho_c = R + x * tan_alpha_;
  const double rho2 = r_ric_m.y * r_ric_m.y + r_ric_m.z * r_ric_m.z;
  const double q = rho2 / (rho_c * rho_c);
  if (q >= 1.0)
    return {{0.0, 0.0, 0.0}, 0.0};

  const double one_q = 1.0 - q;
  const double b = one_q * one_q * one_q;
  const double db_dq = -3.0 * one_q * one_q;

  // Smootherstep ramp over the body's own length, then a cubic fill-in to x = L.
  const double t = x < R ? x / R : 1.0;
  const double ramp = x < R ? t * t * t * (10.0 - 15.0 * t + 6.0 * t * t) : 1.0;
  const double d_ramp = x < R ? 30.0 * t * t * (1.0 - t) * (1.0 - t) / R : 0.0;
  const double u = 1.0 - x / L;
  const double fill = u * u * u, d_fill = -3.0 * u * u / L;
  const double a = ramp * fill, da_dx = d_ramp * fill + ramp * d_fill;

  const double r = norm(r_ric_m);
  const double decay = std::exp(-(r - R) / shape_.debye_length_m);
  const double s = 1.0 - decay, ds_dr = decay / shape_.debye_length_m;

  const double phi = -shape_.depth_V * s * a * b;
  // q depends on x through rho_c and on y, z through rho^2.
  const double dq_dx = -2.0 * rho2 * tan_alpha_ / (rho_c * rho_c * rho_c);
  const double dq_drho2 = 1.0 / (rho_c * rho_c);
  const double k = -shape_.depth_V;
  const double radial = k * ds_dr * a * b / r;  // d/dr of S, times r_hat components below
  const Vec3 grad{radial * r_ric_m.x + k * s * (da_dx * b + a * db_dq * dq_dx),
                  radial * r_ric_m.y + k * s * a * db_dq * dq_drho2 * 2.0 * r_ric_m.y,
                  radial * r_ric_m.z + k * s * a * db_dq * dq_drho2 * 2.0 * r_ric_m.z};
  return {-grad, phi};
}

}  // namespace eglider
