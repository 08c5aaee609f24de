// The coefficients are volume integrals of the fully normalised solid harmonics
//   Y_nm(x) = r^n Pbar_nm(z / r) (cos m lambda, sin m lambda) = W_nm(z, r^2) (x + i y)^m,
//   (C_nm, S_nm) = 1 / ((2n + 1) V R^n) int_body Y_nm dV
// (the addition theorem for 1 / |x - x'| in the normalisation of docs/gravity.md; constant
// density, so the mass M = rho V cancels). Y_nm is a homogeneous polynomial of degree n, so over
// the tetrahedron (origin, facet a b c) the radial part integrates in closed form: with
// x = tau y, y on the facet, dV = tau^2 dtau (y . n) dA and (y . n) dA = det[a, b, c] ds dt,
//   int_tet Y_nm dV = det[a, b, c] / (n + 3) int_{unit triangle} Y_nm(y(s, t)) ds dt,
// and a Gauss rule on the triangle exact to degree n makes the sum over the facets exact.
// det is six times the signed volume: the tetrahedra of a non-convex shape, or of an origin
// outside the body, that lie outside it count negatively and cancel what they should.
#include "host/model/harmonics_from_shape.h"

#include <cmath>
#include <vector>

#include <fmt/format.h>
#include <Eigen/Core>

#include "host/base/errors.h"
#include "host/model/triangle_quadrature.h"

namespace eglider {
namespace {

// Points evaluated side by side: the recursion over n is serial for one point, so blocks of
// independent points, as Eigen's fixed-size arrays (SIMD packets), keep the floating-point units
// busy.
constexpr int kLanes = 8;
using Lanes = Eigen::Array<double, kLanes, 1>;
using LaneMap = Eigen::Map<Lanes>;

struct PointLanes {
  Lanes x, y, z, weight;
};

// W_nm by its column recursion, the kernels' A_nm recursion (spherical_harmonics.h) multiplied
// by r^(n - m): W_mm = A_mm, W_nm = z N1 W_{n-1,m} - r^2 N2 W_{n-2,m}. Polynomials in (x, y, z):
// no division by r, so the origin is an ordinary point. The factors are tabulated once; the
// columns are stored m outermost, (n, m) at column_start[m] + n - m.
class SolidHarmonicColumns {
 public:
  explicit SolidHarmonicColumns(int degree) : degree_(degree) {
    double diagonal = 1.0;  // A_00
    for (int m = 0; m <= degree; ++m) {
      if (m > 0) {
        const double k_m = 2.0, k_below = m == 1 ? 1.0 : 2.0;  // K_0 = 1, K_m = 2
        diagonal *= std::sqrt((2.0 * m + 1.0) * k_m / (2.0 * m * k_below));
      }
      column_start_.push_back(static_cast<int>(n1_.size()));
      diagonal_.push_back(diagonal);
      for (int n = m; n <= degree; ++n) {
        const double l = n, mm = m;
        n1_.push_back(n == m ? 0.0 : std::sqrt((2 * l + 1) * (2 * l - 1) / ((l - mm) * (l + mm))));
        n2_.push_back(n < m + 2 ? 0.0
                                : std::sqrt((l + mm - 1) * (2 * l + 1) * (l - mm - 1) /
                                            ((l + mm) * (l - mm) * (2 * l - 3))));
      }
    }
  }

  int size() const { return static_cast<int>(n1_.size()); }
  int index(int n, int m) const { return column_start_[m] + n - m; }

  // Adds weight * Y_nm of each lane's point to that lane's accumulators: c[k * kLanes + lane],
  // s[k * kLanes + lane] for k = index(n, m).
  void accumulate(const PointLanes& p, double* c, double* s) const {
    const Lanes x = p.x, y = p.y, z = p.z, r2 = x * x + y * y + z * z;
    Lanes re = p.weight, im = Lanes::Zero();  // weight (x + i y)^m, m = 0
    for (int m = 0; m <= degree_; ++m) {
      if (m > 0) {
        const Lanes next_re = re * x - im * y;
        im = re * y + im * x;
        re = next_re;
      }
      Lanes previous = Lanes::Zero(), current = Lanes::Constant(diagonal_[m]);
      int k = column_start_[m];
      for (int n = m;; ++n, ++k) {
        LaneMap(c + k * kLanes) += re * current;
        LaneMap(s + k * kLanes) += im * current;
        if (n == degree_)
          break;
        const Lanes next = n1_[k + 1] * z * current - n2_[k + 1] * r2 * previous;
        previous = current;
        current = next;
      }
    }
  }

 private:
  int degree_;
  std::vector<int> column_start_;
  std::vector<double> diagonal_;  // A_mm
  std::vector<double> n1_, n2_;   // N1, N2 of (n, m), 0 where the recursion has no such term
};

}  // namespace

HarmonicCoefficientSet harmonics_from_shape(const PolyhedronData& shape, int degree,
                                            double reference_radius_m, double gm_m3_s2) {
  const std::vector<TrianglePoint> rule = triangle_gauss_rule(degree);
  const SolidHarmonicColumns columns(degree);
  std::vector<double> c_lanes(static_cast<size_t>(columns.size()) * kLanes, 0.0);
  std::vector<double> s_lanes(c_lanes.size(), 0.0);

  // In units of R, so that |Y_nm| stays near 1 inside the Brillouin sphere at every degree.
  const double inv_radius = 1.0 / reference_radius_m;
  double six_volume = 0.0;  // in R^3
  PointLanes lanes{};
  int filled = 0;
  const auto flush = [&] {
    for (int l = filled; l < kLanes; ++l)
      lanes.x[l] = lanes.y[l] = lanes.z[l] = lanes.weight[l] = 0.0;  // a partial last block
    columns.accumulate(lanes, c_lanes.data(), s_lanes.data());
    filled = 0;
  };
  for (const PolyhedronFacet& f : shape.facets) {
    const Vec3 a = inv_radius * shape.vertices_m[f.v[0]];
    const Vec3 ab = inv_radius * shape.vertices_m[f.v[1]] - a;
    const Vec3 ac = inv_radius * shape.vertices_m[f.v[2]] - a;
    const double det = dot(a, cross(ab, ac));  // det[a, b, c]
    six_volume += det;
    for (const TrianglePoint& q : rule) {
      const Vec3 y = a + q.s * ab + q.t * ac;
      lanes.x[filled] = y.x;
      lanes.y[filled] = y.y;
      lanes.z[filled] = y.z;
      lanes.weight[filled] = det * q.weight;
      if (++filled == kLanes)
        flush();
    }
  }
  if (filled > 0)
    flush();

  HarmonicCoefficientSet set;
  set.path = shape.source;
  set.format = "eglider";
  set.gm_m3_s2 = gm_m3_s2;
  set.reference_radius_m = reference_radius_m;
  set.degree = degree;
  const size_t pairs = static_cast<size_t>(harmonic_index(degree + 1, 0));
  set.c.assign(pairs, 0.0);
  set.s.assign(pairs, 0.0);
  const double volume = six_volume / 6.0;
  for (int m = 0; m <= degree; ++m)
    for (int n = m; n <= degree; ++n) {
      const int k = columns.index(n, m);
      double c = 0.0, s = 0.0;
      for (int l = 0; l < kLanes; ++l) {
        c += c_lanes[k * kLanes + l];
        s += s_lanes[k * kLanes + l];
      }
      const double scale = 1.0 / ((n + 3.0) * (2.0 * n + 1.0) * volume);
      if (!std::isfinite(c * scale) || !std::isfinite(s * scale))
        throw InputError(fmt::format(
            "reference radius {} m: the coefficients of degree {} overflow (the shape reaches "
            "{:.6g} m from the origin, and they grow as (that / R)^n); choose R near that radius",
            reference_radius_m, n, shape.bounding_radius_m));
      set.c[harmonic_index(n, m)] = c * scale;
      set.s[harmonic_index(n, m)] = s * scale;
    }
  // 1 to rounding already; the format, and GM carrying the mass, want it exactly.
  set.c[0] = 1.0;
  return set;
}

}  // namespace eglider
