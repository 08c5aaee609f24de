#pragma once
// The 3 x 3 linear solve the sheath fits of the pic-like and study-calibrated models need.
namespace eglider {

// Cramer's rule; returns false when the system is numerically singular.
bool solve3(const double (&m)[3][3], const double (&b)[3], double (&x)[3]);

}  // namespace eglider
