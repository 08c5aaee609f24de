#include "host/model/semidefinite_cholesky.h"

#include <algorithm>
#include <cmath>

namespace eglider {
namespace {

constexpr double kRelativeTolerance = 1e-12;

}  // namespace

std::optional<Matrix3> semidefinite_cholesky(const Matrix3& a) {
  const double scale = std::max({a[0][0], a[1][1], a[2][2], 0.0});
  const double tolerance = kRelativeTolerance * scale;
  Matrix3 l{};
  for (int j = 0; j < 3; ++j) {
    double pivot = a[j][j];
    for (int k = 0; k < j; ++k)
      pivot -= l[j][k] * l[j][k];
    if (pivot < -tolerance)
      return std::nullopt;
    const bool singular = pivot <= tolerance;
    l[j][j] = singular ? 0.0 : std::sqrt(pivot);
    for (int i = j + 1; i < 3; ++i) {
      double residual = a[i][j];
      for (int k = 0; k < j; ++k)
        residual -= l[i][k] * l[j][k];
      // A zero pivot admits only a zero column: |a_ij|^2 <= a_ii a_jj for any PSD matrix.
      if (singular) {
        if (residual * residual > tolerance * scale)
          return std::nullopt;
      } else {
        l[i][j] = residual / l[j][j];
      }
    }
  }
  return l;
}

}  // namespace eglider
