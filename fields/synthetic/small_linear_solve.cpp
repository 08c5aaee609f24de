#include "fields/synthetic/small_linear_solve.h"

#include <cmath>

namespace eglider {
namespace {

double determinant(const double (&m)[3][3]) {
  return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
         m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
         m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
}

}  // namespace

bool solve3(const double (&m)[3][3], const double (&b)[3], double (&x)[3]) {
  const double det = determinant(m);
  double scale = 0.0;
  for (const auto& row : m)
    for (double v : row)
      scale = std::fmax(scale, std::fabs(v));
  if (!(std::fabs(det) > 1e-12 * scale * scale * scale))
    return false;
  for (int c = 0; c < 3; ++c) {
    double mc[3][3];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        mc[i][j] = j == c ? b[i] : m[i][j];
    x[c] = determinant(mc) / det;
  }
  return true;
}

}  // namespace eglider
