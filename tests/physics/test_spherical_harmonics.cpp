// Spherical-harmonics gravity (Pines, kernels/physics/spherical_harmonics.h) against independent
// references: the point mass at degree 0, the closed-form J2 acceleration, the degree-4 table of
// physics_refs.md section 4a (grav.py, matched by a 40-digit mpmath direct sum), a direct
// Legendre sum in long double at degree and order 50 (written here from the textbook recurrence
// of the fully normalised P_nm(sin phi), poles included), and the gradient tensor against central
// differences of the acceleration, with trace 0 and symmetry.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <vector>

#include "kernels/physics/gravity.h"
#include "kernels/physics/spherical_harmonics.h"
#include "tests/physics/physics_test_support.h"

namespace eglider {
namespace {

using test::report;

constexpr double kMu = 0.0017;  // m^3/s^2, the study's body
constexpr double kRadius = 14.0;

struct Coefficients {
  int degree;
  std::vector<double> c, s;
  explicit Coefficients(int n) : degree(n), c(harmonic_index(n + 1, 0), 0.0), s(c.size(), 0.0) {
    c[0] = 1.0;
  }
  void set(int n, int m, double cnm, double snm) {
    c[harmonic_index(n, m)] = cnm;
    s[harmonic_index(n, m)] = snm;
  }
  HarmonicCoefficients view(double mu = kMu, double radius = kRadius) const {
    return {mu, radius, degree, c.data(), s.data()};
  }
};

double relative_error(Vec3 a, Vec3 b) {
  return norm(a - b) / norm(b);
}

TEST_CASE("Degree 0 is the point mass to rounding", "[gravity][harmonics]") {
  const Coefficients c0(0);
  double worst_a = 0.0, worst_u = 0.0, worst_gradient = 0.0;
  for (const Vec3 r : {Vec3{20, 10, 15}, Vec3{0, 0, 30}, Vec3{0, 0, -30}, Vec3{-1e3, 2e3, 5}}) {
    const HarmonicGravity g = spherical_harmonic_gravity<true>(c0.view(), r);
    worst_a =
        std::fmax(worst_a, relative_error(g.acceleration_m_s2, point_mass_acceleration(kMu, r)));
    worst_u = std::fmax(worst_u, std::fabs(g.potential_m2_s2 / point_mass_potential(kMu, r) - 1.0));
    const Mat3 pm = point_mass_gradient(kMu, r);
    const double scale = 2.0 * kMu / std::pow(norm(r), 3);  // the largest entry's size
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        worst_gradient =
            std::fmax(worst_gradient, std::fabs(g.gradient_s2.m[i][j] - pm.m[i][j]) / scale);
  }
  report("degree 0 vs point mass: |da|/|a| %.2e, dU/U %.2e, gradient %.2e", worst_a, worst_u,
         worst_gradient);
  CHECK(worst_a <= 4e-16);
  CHECK(worst_u <= 4e-16);
  CHECK(worst_gradient <= 1e-15);
}

// physics_refs.md 4a: a = -mu r/r^3 [1 - 1.5 J2 (R/r)^2 (5 z^2/r^2 - 1)] for x, y and
// (5 z^2/r^2 - 3) for z; C20 = -J2 / sqrt(5).
Vec3 j2_closed_form(double j2, Vec3 r) {
  const double rn = norm(r);
  const double q = 1.5 * j2 * (kRadius / rn) * (kRadius / rn);
  const double z2 = r.z * r.z / (rn * rn);
  const double k = -kMu / (rn * rn * rn);
  return {k * r.x * (1.0 - q * (5.0 * z2 - 1.0)), k * r.y * (1.0 - q * (5.0 * z2 - 1.0)),
          k * r.z * (1.0 - q * (5.0 * z2 - 3.0))};
}

TEST_CASE("A J2-only field matches the closed-form J2 acceleration", "[gravity][harmonics]") {
  const double j2 = 0.05 * std::sqrt(5.0);
  Coefficients c(2);
  c.set(2, 0, -j2 / std::sqrt(5.0), 0.0);
  double worst = 0.0;
  for (const Vec3 r :
       {Vec3{20, 10, 15}, Vec3{0, 0, 30}, Vec3{0, 0, -16}, Vec3{15, 0, 0}, Vec3{-3, 40, -22}}) {
    worst = std::fmax(
        worst, relative_error(spherical_harmonic_acceleration(c.view(), r), j2_closed_form(j2, r)));
  }
  // physics_refs.md 4a quotes the closed form at (20, 10, 15) to 9 digits.
  CHECK(relative_error(j2_closed_form(j2, {20, 10, 15}),
                       {-1.69812715e-6, -8.49063575e-7, -1.39204330e-6}) < 1e-8);
  report("J2 vs closed form: max |da|/|a| %.2e", worst);
  CHECK(worst <= 1e-14);
}

Coefficients refs_degree4() {
  Coefficients c(4);
  c.set(2, 0, -0.05, 0.0);
  c.set(2, 2, 0.02, -0.01);
  c.set(3, 0, 0.01, 0.0);
  c.set(3, 1, 0.005, 0.003);
  c.set(3, 3, -0.004, 0.0);
  c.set(4, 0, 0.008, 0.0);
  c.set(4, 2, 0.002, 0.0);
  c.set(4, 4, 0.0, 0.001);
  return c;
}

TEST_CASE("The degree-4 table of physics_refs 4a, poles included", "[gravity][harmonics]") {
  struct Row {
    Vec3 r;
    double u;  // the table's U is positive: eglider's potential is -U
    Vec3 g;
  };
  const Row rows[] = {
      {{20, 10, 15},
       6.3200866013794461e-5,
       {-1.6815371309265381e-6, -8.8576875407041984e-7, -1.3813530629768009e-6}},
      {{-18, 25, -7},
       5.4397192620532704e-5,
       {9.7600812820872307e-7, -1.4058407621974155e-6, 4.1228026289876375e-7}},
      {{40, 0, 0},
       4.2966269257561336e-5,
       {-1.0969000592943786e-6, -5.1208607624957777e-9, -1.8078956126739407e-9}},
      {{0, 0, 30},
       5.550379999012857e-5,
       {6.220444281879216e-9, 3.732266569127531e-9, -1.781981255274526e-6}},
  };
  const Coefficients c = refs_degree4();
  double worst_u = 0.0, worst_g = 0.0;
  for (const Row& row : rows) {
    const HarmonicGravity g = spherical_harmonic_gravity<false>(c.view(), row.r);
    worst_u = std::fmax(worst_u, std::fabs(-g.potential_m2_s2 / row.u - 1.0));
    // Per component relative to |g|: the small components carry the non-central terms.
    worst_g = std::fmax(worst_g, relative_error(g.acceleration_m_s2, row.g));
  }
  report("degree-4 table: max dU/U %.2e, max |dg|/|g| %.2e", worst_u, worst_g);
  CHECK(worst_u <= 1e-14);
  CHECK(worst_g <= 1e-14);
}

// The direct sum: V = mu/r sum (R/r)^n Pbar_nm(sin phi) (C cos m lambda + S sin m lambda), in
// long double, from the standard forward-column recurrence. Q_nm = Pbar_nm / cos(phi) (m >= 1)
// runs the same linear recurrence from a diagonal without the cos(phi) factor, so that the
// east component (1 / (r cos phi)) dV/dlambda stays finite at the poles (the longitude is then
// taken as 0, and the local east/north basis is its limit along that meridian).
struct DirectResult {
  long double potential;
  long double g[3];
};

DirectResult direct_legendre_sum(const Coefficients& c, Vec3 rv) {
  using LD = long double;
  const int nmax = c.degree + 1;  // P_{n,m+1} for the latitude derivative
  const LD x = rv.x, y = rv.y, z = rv.z;
  const LD rho = std::sqrt(x * x + y * y);
  const LD r = std::sqrt(rho * rho + z * z);
  const LD sphi = z / r, cphi = rho / r;
  const LD lambda = std::atan2(y, x);
  std::vector<std::vector<LD>> p(nmax + 1, std::vector<LD>(nmax + 2, 0.0L)), q = p;
  p[0][0] = 1.0L;
  for (int m = 0; m <= nmax; ++m) {
    if (m == 1) {
      q[1][1] = std::sqrt(3.0L);
    } else if (m >= 2) {
      q[m][m] = cphi * std::sqrt((2.0L * m + 1.0L) / (2.0L * m)) * q[m - 1][m - 1];
    }
    if (m >= 1)
      p[m][m] = cphi * q[m][m];
    for (int n = m + 1; n <= nmax; ++n) {
      const LD a = std::sqrt((2.0L * n - 1.0L) * (2.0L * n + 1.0L) / ((LD)(n - m) * (n + m)));
      const LD b = n >= m + 2 ? std::sqrt((2.0L * n + 1.0L) * (n + m - 1.0L) * (n - m - 1.0L) /
                                          ((LD)(n - m) * (n + m) * (2.0L * n - 3.0L)))
                              : 0.0L;
      p[n][m] = a * sphi * p[n - 1][m] - (n >= m + 2 ? b * p[n - 2][m] : 0.0L);
      if (m >= 1)
        q[n][m] = a * sphi * q[n - 1][m] - (n >= m + 2 ? b * q[n - 2][m] : 0.0L);
    }
  }
  LD v = 0, gr = 0, gphi = 0, glam = 0;
  LD ratio_n = 1.0L;
  for (int n = 0; n <= c.degree; ++n) {
    for (int m = 0; m <= n; ++m) {
      const LD cnm = c.c[harmonic_index(n, m)], snm = c.s[harmonic_index(n, m)];
      const LD cs = cnm * std::cos(m * lambda) + snm * std::sin(m * lambda);
      const LD dcs = -cnm * std::sin(m * lambda) + snm * std::cos(m * lambda);
      const LD km = m == 0 ? 1.0L : 2.0L;
      const LD lift = std::sqrt((LD)(n - m) * (n + m + 1.0L) * km / 2.0L);
      const LD dp = lift * p[n][m + 1] - (m >= 1 ? m * sphi * q[n][m] : 0.0L);
      v += ratio_n * p[n][m] * cs;
      gr += -(n + 1.0L) * ratio_n * p[n][m] * cs;
      gphi += ratio_n * dp * cs;
      if (m >= 1)
        glam += ratio_n * m * q[n][m] * dcs;
    }
    ratio_n *= (LD)kRadius / r;
  }
  const LD mu = kMu;
  v *= mu / r;
  const LD k = mu / (r * r);
  gr *= k;
  gphi *= k;
  glam *= k;
  const LD cl = std::cos(lambda), sl = std::sin(lambda);
  DirectResult out{-v, {}};
  out.g[0] = gr * cphi * cl - gphi * sphi * cl - glam * sl;
  out.g[1] = gr * cphi * sl - gphi * sphi * sl + glam * cl;
  out.g[2] = gr * sphi + gphi * cphi;
  return out;
}

// Random C_nm, S_nm of size 1/n^2 from a fixed seed (mt19937_64's raw output, whose sequence the
// standard fixes, mapped to [-1, 1)).
Coefficients random_coefficients(int degree) {
  Coefficients c(degree);
  std::mt19937_64 engine(20211);
  const auto uniform = [&] { return static_cast<double>(engine() >> 11) * 0x1p-52 - 1.0; };
  for (int n = 2; n <= degree; ++n) {
    for (int m = 0; m <= n; ++m) {
      const double cnm = uniform() / (n * n);
      const double snm = m == 0 ? 0.0 : uniform() / (n * n);
      c.set(n, m, cnm, snm);
    }
  }
  return c;
}

TEST_CASE("Degree and order 50 against a long-double direct Legendre sum, poles included",
          "[gravity][harmonics]") {
  const Coefficients c = random_coefficients(50);
  const Vec3 points[] = {{0, 0, 18},   {0, 0, -18},    {1e-9, -2e-9, 25},
                         {17, 0, 0},   {11, -12, 0.5}, {-9, 4, 14},
                         {3, 21, -13}, {-30, -25, 40}, {0, 16, 1e-12}};
  double worst_g = 0.0, worst_u = 0.0, worst_perturbation = 0.0;
  for (const Vec3& r : points) {
    const HarmonicGravity g = spherical_harmonic_gravity<false>(c.view(), r);
    const DirectResult d = direct_legendre_sum(c, r);
    const Vec3 reference{static_cast<double>(d.g[0]), static_cast<double>(d.g[1]),
                         static_cast<double>(d.g[2])};
    worst_u =
        std::fmax(worst_u, std::fabs(g.potential_m2_s2 / static_cast<double>(d.potential) - 1.0));
    worst_g = std::fmax(worst_g, relative_error(g.acceleration_m_s2, reference));
    const Vec3 pm = point_mass_acceleration(kMu, r);
    worst_perturbation =
        std::fmax(worst_perturbation, norm(g.acceleration_m_s2 - reference) / norm(reference - pm));
  }
  report("degree 50 vs direct sum: max dU/U %.2e, max |dg|/|g| %.2e, |dg| / |g - g_point| %.2e",
         worst_u, worst_g, worst_perturbation);
  CHECK(worst_u <= 1e-13);
  CHECK(worst_g <= 1e-13);
  CHECK(worst_perturbation <= 1e-12);
}

Mat3 central_difference_gradient(const HarmonicCoefficients& h, Vec3 r, double step) {
  Mat3 fd{};
  const Vec3 axes[3] = {{step, 0, 0}, {0, step, 0}, {0, 0, step}};
  for (int j = 0; j < 3; ++j) {
    const Vec3 d = (1.0 / (2.0 * step)) * (spherical_harmonic_acceleration(h, r + axes[j]) -
                                           spherical_harmonic_acceleration(h, r - axes[j]));
    fd.m[0][j] = d.x;
    fd.m[1][j] = d.y;
    fd.m[2][j] = d.z;
  }
  return fd;
}

double max_abs(const Mat3& m) {
  double out = 0.0;
  for (const auto& row : m.m)
    for (double v : row)
      out = std::fmax(out, std::fabs(v));
  return out;
}

TEST_CASE("The gradient tensor: finite differences, trace 0 and symmetry outside the body",
          "[gravity][harmonics]") {
  const Coefficients c4 = refs_degree4();
  const Coefficients c50 = random_coefficients(50);
  double worst_fd = 0.0, worst_trace = 0.0, worst_asym = 0.0;
  for (const Coefficients* c : {&c4, &c50}) {
    for (const Vec3 r :
         {Vec3{20, 10, 15}, Vec3{0, 0, 30}, Vec3{0, 0, -19}, Vec3{-18, 25, -7}, Vec3{16, -3, 2}}) {
      const Mat3 g = spherical_harmonic_gradient(c->view(), r);
      const Mat3 fd = central_difference_gradient(c->view(), r, 1e-4);
      const double scale = max_abs(g);
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
          worst_fd = std::fmax(worst_fd, std::fabs(g.m[i][j] - fd.m[i][j]) / scale);
          worst_asym = std::fmax(worst_asym, std::fabs(g.m[i][j] - g.m[j][i]) / scale);
        }
      worst_trace = std::fmax(worst_trace, std::fabs(trace(g)) / scale);
    }
  }
  // physics_refs.md 4a: the Hessian at (20, 10, 15) from central differences of grav.py's g.
  const double table[3][3] = {{4.3891967651e-8, 6.9322596858e-8, 1.1092188737e-7},
                              {6.9322596858e-8, -4.8969931238e-8, 5.9787949857e-8},
                              {1.1092188737e-7, 5.9787949857e-8, 5.0779635850e-9}};
  const Mat3 g = spherical_harmonic_gradient(c4.view(), {20, 10, 15});
  double worst_table = 0.0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      worst_table = std::fmax(worst_table, std::fabs(g.m[i][j] - table[i][j]) / max_abs(g));
  report("gradient: max |G - FD| / max|G| %.2e, |trace| %.2e, asymmetry %.2e, vs 4a table %.2e",
         worst_fd, worst_trace, worst_asym, worst_table);
  CHECK(worst_fd <= 1e-7);
  CHECK(worst_trace <= 1e-13);
  CHECK(worst_asym <= 1e-13);
  CHECK(worst_table <= 1e-9);
}

}  // namespace
}  // namespace eglider
