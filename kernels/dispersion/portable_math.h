#pragma once
// Arithmetic that rounds identically in g++ host code and in nvcc device code, so that a draw
// computed on the GPU equals the CPU draw bit for bit.
//
// Two things differ between the two compilers' output unless the code prevents them:
// - nvcc fuses a * b + c into one FMA (one rounding instead of two) by default; g++ for baseline
//   x86-64 does not. mul_rn / add_rn map to __dmul_rn / __dadd_rn on the device, which nvcc
//   never fuses, and to plain operators on the host. Every product that feeds a sum goes through
//   them. (A host build with FMA code generation, e.g. -march=native, would need
//   -ffp-contract=off for the same guarantee; tests/gpu/test_gpu_dispersion.cpp would catch it.)
// - CUDA's exp / log / erfc are not glibc's: they differ in the last bits. exp_rn and log_rn
//   below are built only from IEEE operations (+ - * /, sqrt, floor, exact bit manipulation),
//   which both sides round correctly, so they give the same bits everywhere.
#include <cmath>
#include <cstring>

#include "kernels/physics/hd.h"

namespace eglider {

EGLIDER_HD double mul_rn(double a, double b) {
#if defined(__CUDA_ARCH__)
  return __dmul_rn(a, b);
#else
  return a * b;
#endif
}

EGLIDER_HD double add_rn(double a, double b) {
#if defined(__CUDA_ARCH__)
  return __dadd_rn(a, b);
#else
  return a + b;
#endif
}

// a * b + c with two roundings on both sides (never an FMA).
EGLIDER_HD double madd(double a, double b, double c) {
  return add_rn(mul_rn(a, b), c);
}

// Horner evaluation, c[0] the highest-degree coefficient.
template <int N>
EGLIDER_HD double horner(double x, const double (&c)[N]) {
  double p = c[0];
  for (int i = 1; i < N; ++i)
    p = madd(p, x, c[i]);
  return p;
}

EGLIDER_HD unsigned long long double_bits(double x) {
#if defined(__CUDA_ARCH__)
  return static_cast<unsigned long long>(__double_as_longlong(x));
#else
  unsigned long long bits;
  std::memcpy(&bits, &x, sizeof bits);
  return bits;
#endif
}

EGLIDER_HD double bits_double(unsigned long long bits) {
#if defined(__CUDA_ARCH__)
  return __longlong_as_double(static_cast<long long>(bits));
#else
  double x;
  std::memcpy(&x, &bits, sizeof x);
  return x;
#endif
}

EGLIDER_HD double infinity_rn() {
  return bits_double(0x7ff0000000000000ull);
}
EGLIDER_HD double nan_rn() {
  return bits_double(0x7ff8000000000000ull);
}

// 2^k for -1022 <= k <= 1023, from its exponent bits (exact).
EGLIDER_HD double pow2_rn(int k) {
  return bits_double(static_cast<unsigned long long>(k + 1023) << 52);
}

// x * 2^k for |k| <= 1600. Splitting the factor keeps the first product normal, so a subnormal
// or overflowing result is rounded once, as a single multiplication would.
EGLIDER_HD double scale_pow2(double x, int k) {
  if (k > 1000)
    return mul_rn(mul_rn(x, pow2_rn(k - 600)), pow2_rn(600));
  if (k < -1000)
    return mul_rn(mul_rn(x, pow2_rn(k + 600)), pow2_rn(-600));
  return mul_rn(x, pow2_rn(k));
}

// ln 2 split so that k * kLn2Hi is exact for |k| < 2^21 (the low 21 bits of kLn2Hi are zero).
constexpr double kLn2Hi = 6.93147180369123816490e-01;
constexpr double kLn2Lo = 1.90821492927058770002e-10;

// e^x to about 1 ulp: x = k ln 2 + r with |r| <= ln2 / 2, e^r from its Taylor series (the
// degree-14 remainder is below 5e-18 there).
EGLIDER_HD double exp_rn(double x) {
  if (x != x)
    return x;
  if (x < -746.0)
    return 0.0;
  if (x > 710.0)
    return infinity_rn();
  constexpr double kLog2e = 1.4426950408889634;
  const double k = std::floor(madd(x, kLog2e, 0.5));
  const double r = add_rn(add_rn(x, -mul_rn(k, kLn2Hi)), -mul_rn(k, kLn2Lo));
  constexpr double kInverseFactorial[] = {1.0 / 87178291200.0, 1.0 / 6227020800.0,
                                          1.0 / 479001600.0,   1.0 / 39916800.0,
                                          1.0 / 3628800.0,     1.0 / 362880.0,
                                          1.0 / 40320.0,       1.0 / 5040.0,
                                          1.0 / 720.0,         1.0 / 120.0,
                                          1.0 / 24.0,          1.0 / 6.0,
                                          1.0 / 2.0,           1.0};
  const double expm1_r = mul_rn(horner(r, kInverseFactorial), r);
  return scale_pow2(add_rn(1.0, expm1_r), static_cast<int>(k));
}

// ln x to about 1 ulp: x = 2^e m with sqrt(1/2) < m <= sqrt(2), f = m - 1 (exact), and
// ln(1 + f) = 2 atanh(s) = f - s (f - 2 s^2 P(s^2)) with s = f / (2 + f) and P the atanh series
// 1/3 + z/5 + z^2/7 + ... (|s| < 0.172: twelve terms leave a remainder below 1e-19). Writing it
// as f minus a small correction keeps the rounding of s out of the leading term.
EGLIDER_HD double log_rn(double x) {
  if (!(x > 0.0))
    return x == 0.0 ? -infinity_rn() : nan_rn();
  if (x == infinity_rn())
    return x;
  int e = 0;
  if (x < pow2_rn(-1022)) {
    x = mul_rn(x, pow2_rn(54));
    e = -54;
  }
  const unsigned long long bits = double_bits(x);
  e += static_cast<int>(bits >> 52) - 1023;
  double m = bits_double((bits & 0x000fffffffffffffull) | 0x3ff0000000000000ull);
  if (m > 1.4142135623730951) {
    m = mul_rn(m, 0.5);
    ++e;
  }
  const double f = add_rn(m, -1.0);
  const double s = f / add_rn(2.0, f);
  const double z = mul_rn(s, s);
  constexpr double kAtanhSeries[] = {1.0 / 25.0, 1.0 / 23.0, 1.0 / 21.0, 1.0 / 19.0,
                                     1.0 / 17.0, 1.0 / 15.0, 1.0 / 13.0, 1.0 / 11.0,
                                     1.0 / 9.0,  1.0 / 7.0,  1.0 / 5.0,  1.0 / 3.0};
  const double two_z_p = mul_rn(mul_rn(2.0, z), horner(z, kAtanhSeries));
  const double log_m = add_rn(f, -mul_rn(s, add_rn(f, -two_z_p)));
  const double k = static_cast<double>(e);
  return add_rn(mul_rn(k, kLn2Hi), add_rn(log_m, mul_rn(k, kLn2Lo)));
}

}  // namespace eglider
