#include "analysis/stability.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <vector>

namespace eglider {
namespace {

// Curvatures closer to zero than this fraction of the largest scale count as zero: H comes from
// interpolated fields with ~1e-12 relative noise at best.
constexpr double kRelativeTolerance = 1e-9;
// Roots of P off the real axis by less than this fraction are real (companion-matrix roots of a
// double root carry sqrt(eps) ~ 1e-8 noise).
constexpr double kRealRootTolerance = 1e-6;

Eigen::Matrix3d to_eigen(const Mat3& m) {
  Eigen::Matrix3d e;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      e(i, j) = 0.5 * (m.m[i][j] + m.m[j][i]);
  return e;
}

// P(Lambda) = det(Lambda I + lambda G + H) with Lambda = lambda^2 (physics_refs.md section 6).
std::array<double, 3> characteristic_coefficients(const Eigen::Matrix3d& h, double n) {
  const double n2 = n * n;
  const double a2 = h.trace() + 4.0 * n2;
  const double a1 = (h(0, 0) * h(1, 1) - h(0, 1) * h(0, 1)) +
                    (h(0, 0) * h(2, 2) - h(0, 2) * h(0, 2)) +
                    (h(1, 1) * h(2, 2) - h(1, 2) * h(1, 2)) + 4.0 * n2 * h(2, 2);
  return {a2, a1, h.determinant()};
}

// The cubic's roots Lambda: eigenvalues of its companion matrix.
std::array<std::complex<double>, 3> cubic_roots(const std::array<double, 3>& a) {
  Eigen::Matrix3d companion = Eigen::Matrix3d::Zero();
  companion(0, 0) = -a[0];
  companion(0, 1) = -a[1];
  companion(0, 2) = -a[2];
  companion(1, 0) = 1.0;
  companion(2, 1) = 1.0;
  const Eigen::Vector3cd roots = companion.eigenvalues();
  return {roots(0), roots(1), roots(2)};
}

std::string mode_type(const std::array<std::complex<double>, 3>& lambda_sq) {  // scaled to O(1)
  std::vector<std::string> modes;
  int complex_roots = 0;
  for (const auto& root : lambda_sq) {
    if (std::abs(root.imag()) > kRealRootTolerance) {
      ++complex_roots;
      continue;
    }
    if (std::abs(root.real()) <= kRelativeTolerance)
      modes.push_back("null");
    else
      modes.push_back(root.real() > 0.0 ? "saddle" : "center");
  }
  for (int i = 0; i < complex_roots / 2; ++i)
    modes.push_back("focus");
  const auto rank = [](const std::string& m) {
    return m == "saddle" ? 0 : m == "focus" ? 1 : m == "null" ? 2 : 3;
  };
  std::stable_sort(modes.begin(), modes.end(),
                   [&](const std::string& a, const std::string& b) { return rank(a) < rank(b); });
  std::string out;
  for (const auto& m : modes)
    out += (out.empty() ? "" : " x ") + m;
  return out;
}

}  // namespace

StabilityResult classify_equilibrium(const Mat3& hessian_s2, double mean_motion_rad_s) {
  const Eigen::Matrix3d h = to_eigen(hessian_s2);
  const double n = mean_motion_rad_s;
  StabilityResult result{};

  const Eigen::Vector3d curvatures =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(h).eigenvalues();
  const double scale = std::max(curvatures.cwiseAbs().maxCoeff(), 4.0 * n * n);
  for (int i = 0; i < 3; ++i) {
    result.hessian_eigenvalues_s2[i] = curvatures(i);
    result.negative_curvatures += curvatures(i) < -kRelativeTolerance * scale ? 1 : 0;
  }
  const bool definite = curvatures.minCoeff() > kRelativeTolerance * scale;

  Eigen::Matrix<double, 6, 6> a = Eigen::Matrix<double, 6, 6>::Zero();
  a.topRightCorner<3, 3>() = Eigen::Matrix3d::Identity();
  a.bottomLeftCorner<3, 3>() = -h;
  Eigen::Matrix3d coriolis = Eigen::Matrix3d::Zero();
  coriolis(0, 1) = -2.0 * n;
  coriolis(1, 0) = 2.0 * n;
  a.bottomRightCorner<3, 3>() = -coriolis;
  const Eigen::Matrix<std::complex<double>, 6, 1> lambda = a.eigenvalues();
  for (int i = 0; i < 6; ++i)
    result.linear_eigenvalues_rad_s[i] = lambda(i);
  std::sort(result.linear_eigenvalues_rad_s.begin(), result.linear_eigenvalues_rad_s.end(),
            [](const auto& x, const auto& y) {
              return x.real() != y.real() ? x.real() > y.real() : x.imag() > y.imag();
            });

  const auto coefficients = characteristic_coefficients(h, n);

  // Spectral stability: three distinct negative real roots Lambda, i.e. a2, a1, a0 > 0 and a
  // positive discriminant. Coefficients scaled to order one: unscaled they span 1e-14..1e-42.
  const std::array<double, 3> scaled{coefficients[0] / scale, coefficients[1] / (scale * scale),
                                     coefficients[2] / (scale * scale * scale)};
  const double c2 = scaled[0], c1 = scaled[1], c0 = scaled[2];
  const double discriminant = 18.0 * c2 * c1 * c0 - 4.0 * c2 * c2 * c2 * c0 + c2 * c2 * c1 * c1 -
                              4.0 * c1 * c1 * c1 - 27.0 * c0 * c0;
  const bool spectrally_stable = c2 > 0.0 && c1 > 0.0 && c0 > 0.0 && discriminant > 0.0;
  // Both stable cases have three centres by theory; the companion roots of a repeated Lambda carry
  // sqrt(eps) noise that must not read as a focus.
  result.mode_type =
      definite || spectrally_stable ? "center x center x center" : mode_type(cubic_roots(scaled));
  if (definite)
    result.stability = StabilityClass::kStable;
  else if (result.negative_curvatures == 2 && spectrally_stable)
    result.stability = StabilityClass::kGyroscopicallyStable;
  else
    result.stability = StabilityClass::kUnstable;
  return result;
}

const char* stability_class_name(StabilityClass stability) {
  switch (stability) {
    case StabilityClass::kStable:
      return "stable";
    case StabilityClass::kGyroscopicallyStable:
      return "gyroscopically_stable";
    case StabilityClass::kUnstable:
    default:
      return "unstable";
  }
}

}  // namespace eglider
