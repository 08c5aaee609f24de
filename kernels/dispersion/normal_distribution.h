#pragma once
// The standard normal distribution function and its inverse, FP64, identical on host and device
// (portable_math.h says why the libm functions are not used).
//
// normal_cdf: W. J. Cody's rational Chebyshev approximations (ANORM, SPECFUN; Cody, Math. Comp.
//   23, 1969), relative error near 1e-16 in the lower tail down to x = -37.5 (below, 0). The
//   upper tail Q(x) = 1 - Phi(x) keeps its relative accuracy as normal_cdf(-x).
// normal_quantile: M. J. Wichura, Algorithm AS 241 (PPND16), Appl. Statist. 37 (1988) 477-484,
//   relative error about 1e-16 for 1e-300 < p < 1 - 1e-16.
#include <cmath>

#include "kernels/dispersion/portable_math.h"
#include "kernels/physics/hd.h"

namespace eglider {

// e^(-y^2 / 2) without the rounding of y^2 magnified in the tail: y = t + d with t a multiple of
// 1/16, so t^2 / 2 is exact and only the small remainder (y - t)(y + t) / 2 is rounded.
EGLIDER_HD double half_gaussian_exp(double y) {
  const double t = mul_rn(std::floor(mul_rn(y, 16.0)), 0.0625);
  const double d = mul_rn(add_rn(y, -t), add_rn(y, t));
  return mul_rn(exp_rn(mul_rn(mul_rn(-t, t), 0.5)), exp_rn(mul_rn(-d, 0.5)));
}

// Q(y) = P(Z > y) for y > 0.66291, relative accuracy kept however small Q is.
EGLIDER_HD double normal_tail(double y) {
  constexpr double kRoot32 = 5.656854248;
  if (y <= kRoot32) {
    constexpr double kC[] = {
        1.0765576773720192317e-8, 3.9894151208813466764e-1, 8.8831497943883759412e00,
        9.3506656132177855979e01, 5.9727027639480026226e02, 2.4945375852903726711e03,
        6.8481904505362823326e03, 1.1602651437647350124e04, 9.8427148383839780218e03};
    constexpr double kD[] = {1.0,
                             2.2266688044328115691e01,
                             2.3538790178262499861e02,
                             1.5193775994075548050e03,
                             6.4855582982667607550e03,
                             1.8615571640885098091e04,
                             3.4900952721145977266e04,
                             3.8912003286093271411e04,
                             1.9685429676859990727e04};
    return mul_rn(half_gaussian_exp(y), horner(y, kC) / horner(y, kD));
  }
  if (y >= 37.519)
    return 0.0;
  constexpr double kP[] = {2.307344176494017303e-2, 2.1589853405795699e-1,
                           1.274011611602473639e-1, 2.2235277870649807e-2,
                           1.421619193227893466e-3, 2.9112874951168792e-5};
  constexpr double kQ[] = {1.0,
                           1.28426009614491121e00,
                           4.68238212480865118e-1,
                           6.59881378689285515e-2,
                           3.78239633202758244e-3,
                           7.29751555083966205e-5};
  constexpr double kInvSqrt2Pi = 3.9894228040143267794e-1;
  const double w = 1.0 / mul_rn(y, y);
  const double correction = mul_rn(w, horner(w, kP) / horner(w, kQ));
  return mul_rn(half_gaussian_exp(y), add_rn(kInvSqrt2Pi, -correction) / y);
}

// Phi(x) = P(Z <= x).
EGLIDER_HD double normal_cdf(double x) {
  if (x != x)
    return x;
  const double y = std::fabs(x);
  if (y <= 0.66291) {
    constexpr double kA[] = {6.5682337918207449113e-2, 2.2352520354606839287e00,
                             1.6102823106855587881e02, 1.0676894854603709582e03,
                             1.8154981253343561249e04};
    constexpr double kB[] = {1.0, 4.7202581904688241870e01, 9.7609855173777669322e02,
                             1.0260932208618978205e04, 4.5507789335026729956e04};
    const double z = mul_rn(x, x);
    return add_rn(0.5, mul_rn(x, horner(z, kA) / horner(z, kB)));
  }
  const double tail = normal_tail(y);
  return x < 0.0 ? tail : add_rn(1.0, -tail);
}

// Phi^-1(p); -inf for p <= 0, +inf for p >= 1.
EGLIDER_HD double normal_quantile(double p) {
  if (p != p)
    return p;
  if (p <= 0.0)
    return -infinity_rn();
  if (p >= 1.0)
    return infinity_rn();
  const double q = add_rn(p, -0.5);
  if (std::fabs(q) <= 0.425) {
    constexpr double kA[] = {2.5090809287301226727e+3, 3.3430575583588128105e+4,
                             6.7265770927008700853e+4, 4.5921953931549871457e+4,
                             1.3731693765509461125e+4, 1.9715909503065514427e+3,
                             1.3314166789178437745e+2, 3.3871328727963666080e+0};
    constexpr double kB[] = {5.2264952788528545610e+3, 2.8729085735721942674e+4,
                             3.9307895800092710610e+4, 2.1213794301586595867e+4,
                             5.3941960214247511077e+3, 6.8718700749205790830e+2,
                             4.2313330701600911252e+1, 1.0};
    const double r = add_rn(0.180625, -mul_rn(q, q));
    return mul_rn(q, horner(r, kA)) / horner(r, kB);
  }
  // The smaller tail probability, so that p near 1 loses nothing to 1 - p.
  const double tail = q < 0.0 ? p : add_rn(1.0, -p);
  double r = std::sqrt(-log_rn(tail));
  double value;
  if (r <= 5.0) {
    r = add_rn(r, -1.6);
    constexpr double kC[] = {7.74545014278341407640e-4, 2.27238449892691845833e-2,
                             2.41780725177450611770e-1, 1.27045825245236838258e+0,
                             3.64784832476320460504e+0, 5.76949722146069140550e+0,
                             4.63033784615654529590e+0, 1.42343711074968357734e+0};
    constexpr double kD[] = {1.05075007164441684324e-9, 5.47593808499534494600e-4,
                             1.51986665636164571966e-2, 1.48103976427480074590e-1,
                             6.89767334985100004550e-1, 1.67638483018380384940e+0,
                             2.05319162663775882187e+0, 1.0};
    value = horner(r, kC) / horner(r, kD);
  } else {
    r = add_rn(r, -5.0);
    constexpr double kE[] = {2.01033439929228813265e-7, 2.71155556874348757815e-5,
                             1.24266094738807843860e-3, 2.65321895265761230930e-2,
                             2.96560571828504891230e-1, 1.78482653991729133580e+0,
                             5.46378491116411436990e+0, 6.65790464350110377720e+0};
    constexpr double kF[] = {2.04426310338993978564e-15, 1.42151175831644588870e-7,
                             1.84631831751005468180e-5,  7.86869131145613259100e-4,
                             1.48753612908506148525e-2,  1.36929880922735805310e-1,
                             5.99832206555887937690e-1,  1.0};
    value = horner(r, kE) / horner(r, kF);
  }
  return q < 0.0 ? -value : value;
}

}  // namespace eglider
