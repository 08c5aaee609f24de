#include "host/model/triangle_quadrature.h"

#include <boost/math/special_functions/legendre.hpp>

namespace eglider {
namespace {

struct GaussNode {
  double x, weight;  // on [0, 1]
};

// Gauss-Legendre on [0, 1] from Boost.Math's zeros of P_q (the non-negative half; the rest by
// symmetry), with the weights 2 / ((1 - z^2) P_q'(z)^2) of [-1, 1] halved.
std::vector<GaussNode> gauss_legendre_unit(int points) {
  std::vector<GaussNode> nodes;
  for (const double z : boost::math::legendre_p_zeros<double>(points)) {
    const double slope = boost::math::legendre_p_prime(points, z);
    const double weight = 1.0 / ((1.0 - z * z) * slope * slope);
    nodes.push_back({0.5 * (1.0 + z), weight});
    if (z != 0.0)
      nodes.push_back({0.5 * (1.0 - z), weight});
  }
  return nodes;
}

}  // namespace

std::vector<TrianglePoint> triangle_gauss_rule(int degree) {
  const std::vector<GaussNode> line = gauss_legendre_unit((degree + 3) / 2);
  std::vector<TrianglePoint> rule;
  rule.reserve(line.size() * line.size());
  for (const GaussNode& a : line)
    for (const GaussNode& b : line)
      rule.push_back({a.x, (1.0 - a.x) * b.x, a.weight * b.weight * (1.0 - a.x)});
  return rule;
}

}  // namespace eglider
