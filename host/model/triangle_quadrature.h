#pragma once
// Gauss rules on the unit triangle {(s, t): s, t >= 0, s + t <= 1}, exact for every polynomial
// up to a given total degree: the collapsed (Duffy) product s = a, t = (1 - a) b over the unit
// square, Gauss-Legendre in a and in b, with the Jacobian 1 - a folded into the weights.
#include <vector>

namespace eglider {

struct TrianglePoint {
  double s, t;    // the point a + s (b - a) + t (c - a) of a triangle (a, b, c)
  double weight;  // the weights sum to 1/2, the unit triangle's area
};

// q^2 points with q = ceil((degree + 2) / 2): a polynomial of total degree d in (s, t) becomes one
// of degree d + 1 in a (the Jacobian's factor) and d in b, and q-point Gauss-Legendre is exact to
// degree 2q - 1.
std::vector<TrianglePoint> triangle_gauss_rule(int degree);

}  // namespace eglider
