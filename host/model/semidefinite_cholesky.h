#pragma once
// Cholesky factor of a covariance that may be singular (a component held fixed, or two that move
// together), which is still a valid covariance but defeats the textbook factorisation.
#include <array>
#include <optional>

namespace eglider {

using Matrix3 = std::array<std::array<double, 3>, 3>;

// Lower-triangular L with L L^T = a, for a symmetric positive semi-definite a; nullopt when a is
// not (within rounding: pivots down to -1e-12 times the largest diagonal entry count as zero).
std::optional<Matrix3> semidefinite_cholesky(const Matrix3& a);

}  // namespace eglider
