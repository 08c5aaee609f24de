#pragma once
// Spherical-harmonics gravity in Pines' singularity-free formulation (study eqs. 15-17) with the
// fully normalised derived Legendre functions A_nm(u) and their stable column recursion
// (docs/gravity.md). Potential, acceleration and gravity-gradient tensor in the body-fixed frame
// of the coefficients. No allocation and no arrays: each column m runs its recursion over n with
// three rolling values per column, so the scratch is O(1) for any degree (GPU registers only).
#include <cmath>

#include "kernels/physics/hd.h"
#include "kernels/physics/vec3.h"

namespace eglider {

// The largest degree a coefficient file may give; checked before anything is allocated.
inline constexpr int kMaxHarmonicDegree = 200;

// Fully normalised C_nm, S_nm (geodesy normalisation, no Condon-Shortley phase), packed by degree:
// index n (n + 1) / 2 + m for 0 <= m <= n <= degree. The arrays belong to the caller (host or
// device memory, matching where the function runs).
struct HarmonicCoefficients {
  double gm_m3_s2;
  double reference_radius_m;
  int degree;
  const double* c;
  const double* s;
};

EGLIDER_HD int harmonic_index(int n, int m) {
  return n * (n + 1) / 2 + m;
}

struct HarmonicGravity {
  double potential_m2_s2;  // potential energy per unit mass, negative (eglider's sign: -GM/r)
  Vec3 acceleration_m_s2;
  Mat3 gradient_s2;  // d a_i / d r_j, symmetric, trace 0 outside the masses
};

namespace detail {

// K_m of the normalisation: 1 for m = 0, else 2.
EGLIDER_HD double harmonic_k(int m) {
  return m == 0 ? 1.0 : 2.0;
}

// dA_nm/du = harmonic_lift(n, m) A_{n,m+1} (the derivative of the derived Legendre function
// lowers the normalisation by one order).
EGLIDER_HD double harmonic_lift(int n, int m) {
  return std::sqrt(static_cast<double>(n - m) * (n + m + 1) * harmonic_k(m) / harmonic_k(m + 1));
}

// One column m of A_nm(u), n = m, m+1, ...: seeded by its diagonal value, then
// A_nm = u N1 A_{n-1,m} - N2 A_{n-2,m} (Lundberg-Schutz style, exact).
struct LegendreColumn {
  int m;
  int n;  // degree of `value`
  double value, previous;

  EGLIDER_HD void start(int order, double diagonal) {
    m = order;
    n = order;
    value = diagonal;
    previous = 0.0;
  }
  EGLIDER_HD void advance(double u) {
    const int l = n + 1;
    const double n1 = std::sqrt(static_cast<double>(2 * l + 1) * (2 * l - 1) /
                                (static_cast<double>(l - m) * (l + m)));
    double next = u * n1 * value;
    if (l >= m + 2) {
      const double n2 = std::sqrt(static_cast<double>(l + m - 1) * (2 * l + 1) * (l - m - 1) /
                                  (static_cast<double>(l + m) * (l - m) * (2 * l - 3)));
      next -= n2 * previous;
    }
    previous = value;
    value = next;
    n = l;
  }
  // A_{l,m} for l = n or 0 above the diagonal (l < m).
  EGLIDER_HD double at(int l) const { return l < m ? 0.0 : value; }
};

// A_mm from A_{m-1,m-1}: sqrt((2m + 1) K_m / (2m K_{m-1})).
EGLIDER_HD double next_diagonal(int m, double diagonal_below) {
  return std::sqrt((2.0 * m + 1.0) * harmonic_k(m) / (2.0 * m * harmonic_k(m - 1))) *
         diagonal_below;
}

}  // namespace detail

// Potential, acceleration and (when with_gradient) the gradient tensor at r_m in the body frame.
// With P_n(s, t, u) = sum_m A_nm(u) D_nm(s, t), D_nm = C R_m + S I_m, (R_m + i I_m) = (s + i t)^m
// and sigma_n = GM / r^2 (R/r)^n, the potential is r sum sigma_n P_n; the chain rule through
// r and (s, t, u) = r_hat gives a_k = sum sigma_n dP_n/ds_k and the radial term
// a4 = -sum sigma_n ((n + 1) P_n + r_hat . grad P_n), g = (a1, a2, a3) + r_hat a4 (Pines' eq. 16),
// and differentiating once more the tensor of eq. 17 (docs/gravity.md).
template <bool WithGradient>
EGLIDER_HD HarmonicGravity spherical_harmonic_gravity(const HarmonicCoefficients& h, Vec3 r_m) {
  const double r2 = dot(r_m, r_m);
  const double r = std::sqrt(r2);
  const double inv_r = 1.0 / r;
  const double s = r_m.x * inv_r, t = r_m.y * inv_r, u = r_m.z * inv_r;
  const double ratio = h.reference_radius_m * inv_r;
  const double sigma0 = h.gm_m3_s2 / r2;

  // Sums over (n, m) weighted by sigma_n: P, (n + 1) P, (n + 1)(n + 2) P, grad P, (n + 2) grad P
  // and the (s, t, u) Hessian of P (p_tt = -p_ss: D_nm is harmonic in (s, t)).
  double sum_p = 0.0, sum_n1_p = 0.0, sum_n12_p = 0.0;
  double ps = 0.0, pt = 0.0, pu = 0.0;
  double ps2 = 0.0, pt2 = 0.0, pu2 = 0.0;
  double pss = 0.0, pst = 0.0, psu = 0.0, ptu = 0.0, puu = 0.0;

  // (s + i t)^m and its two predecessors.
  double re = 1.0, im = 0.0, re1 = 0.0, im1 = 0.0, re2 = 0.0, im2 = 0.0;
  double diagonal = 1.0;    // A_mm
  double sigma_m = sigma0;  // sigma_m = sigma0 ratio^m
  for (int m = 0; m <= h.degree; ++m) {
    if (m > 0) {
      re2 = re1;
      im2 = im1;
      re1 = re;
      im1 = im;
      re = s * re1 - t * im1;
      im = s * im1 + t * re1;
      diagonal = detail::next_diagonal(m, diagonal);
      sigma_m *= ratio;
    }
    // Columns m, m+1 and m+2, advanced together so that A_{n,m+1}, A_{n,m+2} are at hand.
    detail::LegendreColumn c0{}, c1{}, c2{};
    c0.start(m, diagonal);
    const double diagonal1 = detail::next_diagonal(m + 1, diagonal);
    c1.start(m + 1, diagonal1);
    if (WithGradient)
      c2.start(m + 2, detail::next_diagonal(m + 2, diagonal1));
    double sigma = sigma_m;
    for (int n = m; n <= h.degree; ++n) {
      if (n > m) {
        c0.advance(u);
        if (n > m + 1)
          c1.advance(u);
        if (WithGradient && n > m + 2)
          c2.advance(u);
        sigma *= ratio;
      }
      const int k = harmonic_index(n, m);
      const double cnm = h.c[k], snm = h.s[k];
      const double a = c0.value;
      const double a_u = detail::harmonic_lift(n, m) * c1.at(n);
      const double d = cnm * re + snm * im;
      const double e = cnm * re1 + snm * im1;  // D_s / m
      const double f = snm * re1 - cnm * im1;  // D_t / m
      const double p = a * d;
      sum_p += sigma * p;
      sum_n1_p += sigma * (n + 1) * p;
      const double p_s = m * a * e, p_t = m * a * f, p_u = a_u * d;
      ps += sigma * p_s;
      pt += sigma * p_t;
      pu += sigma * p_u;
      if (WithGradient) {
        sum_n12_p += sigma * (n + 1) * (n + 2) * p;
        ps2 += sigma * (n + 2) * p_s;
        pt2 += sigma * (n + 2) * p_t;
        pu2 += sigma * (n + 2) * p_u;
        const double a_uu =
            n < m + 2 ? 0.0
                      : detail::harmonic_lift(n, m) * detail::harmonic_lift(n, m + 1) * c2.value;
        const double mm1 = static_cast<double>(m) * (m - 1);
        const double g = cnm * re2 + snm * im2;   // D_ss / (m (m - 1))
        const double hh = snm * re2 - cnm * im2;  // D_st / (m (m - 1))
        pss += sigma * mm1 * a * g;
        pst += sigma * mm1 * a * hh;
        psu += sigma * m * a_u * e;
        ptu += sigma * m * a_u * f;
        puu += sigma * a_uu * d;
      }
    }
  }

  const double sv[3] = {s, t, u};
  const double radial = -(sum_n1_p + s * ps + t * pt + u * pu);  // Pines' a4
  HarmonicGravity out{};
  out.potential_m2_s2 = -r * sum_p;
  out.acceleration_m_s2 = {ps + s * radial, pt + t * radial, pu + u * radial};
  if (WithGradient) {
    const double p2[3] = {ps2, pt2, pu2};
    const double tt[3][3] = {{pss, pst, psu}, {pst, -pss, ptu}, {psu, ptu, puu}};
    double t_s[3];
    for (int i = 0; i < 3; ++i)
      t_s[i] = tt[i][0] * s + tt[i][1] * t + tt[i][2] * u;
    const double s_t_s = t_s[0] * s + t_s[1] * t + t_s[2] * u;
    const double s_p2 = p2[0] * s + p2[1] * t + p2[2] * u;
    const double w = sum_n12_p + 2.0 * s_p2 + s_t_s;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        out.gradient_s2.m[i][j] =
            inv_r * (tt[i][j] - sv[j] * (p2[i] + t_s[i]) - sv[i] * (p2[j] + t_s[j]) +
                     sv[i] * sv[j] * w + radial * ((i == j ? 1.0 : 0.0) - sv[i] * sv[j]));
  }
  return out;
}

EGLIDER_HD Vec3 spherical_harmonic_acceleration(const HarmonicCoefficients& h, Vec3 r_m) {
  return spherical_harmonic_gravity<false>(h, r_m).acceleration_m_s2;
}
EGLIDER_HD double spherical_harmonic_potential(const HarmonicCoefficients& h, Vec3 r_m) {
  return spherical_harmonic_gravity<false>(h, r_m).potential_m2_s2;
}
EGLIDER_HD Mat3 spherical_harmonic_gradient(const HarmonicCoefficients& h, Vec3 r_m) {
  return spherical_harmonic_gravity<true>(h, r_m).gradient_s2;
}

}  // namespace eglider
