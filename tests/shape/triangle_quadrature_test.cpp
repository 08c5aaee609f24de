// The triangle rule integrates every monomial s^i t^j of total degree up to its degree exactly:
// over the unit triangle, int s^i t^j ds dt = i! j! / (i + j + 2)! (the Dirichlet integral).
#include <catch2/catch.hpp>

#include <cmath>

#include "host/model/triangle_quadrature.h"

namespace eglider {
namespace {

// i! j! / (i + j + 2)! as 1 / ((i + j + 1)(i + j + 2)) times prod_k k / (j + k), each factor
// rounded once.
double dirichlet_integral(int i, int j) {
  double value = 1.0 / ((i + j + 1.0) * (i + j + 2.0));
  for (int k = 1; k <= i; ++k)
    value *= static_cast<double>(k) / (j + k);
  return value;
}

TEST_CASE("The triangle Gauss rule is exact to its degree", "[quadrature]") {
  for (int degree : {0, 1, 2, 3, 7, 20, 51}) {
    const std::vector<TrianglePoint> rule = triangle_gauss_rule(degree);
    const int per_axis = (degree + 3) / 2;
    REQUIRE(rule.size() == static_cast<size_t>(per_axis * per_axis));
    bool inside = true;
    for (const TrianglePoint& p : rule)
      inside = inside && p.s > 0.0 && p.t > 0.0 && p.s + p.t < 1.0;
    CHECK(inside);
    double worst = 0.0;
    for (int i = 0; i <= degree; ++i)
      for (int j = 0; i + j <= degree; ++j) {
        double sum = 0.0;
        for (const TrianglePoint& p : rule)
          sum += p.weight * std::pow(p.s, i) * std::pow(p.t, j);
        const double exact = dirichlet_integral(i, j);
        worst = std::max(worst, std::fabs(sum - exact) / exact);
      }
    INFO("degree " << degree);
    // Rounding only: a few ulps per point of the sum (at most 729 points).
    CHECK(worst < 1e-13);
  }
}

}  // namespace
}  // namespace eglider
