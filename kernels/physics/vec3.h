#pragma once
// Plain 3-vectors and 3x3 matrices for the physics core: POD, register-friendly, no Eigen on the
// device path (Eigen stays on the host, for linear algebra the analyses need).
#include <cmath>

#include "kernels/physics/hd.h"

namespace eglider {

struct Vec3 {
  double x, y, z;
};

EGLIDER_HD Vec3 operator+(Vec3 a, Vec3 b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
EGLIDER_HD Vec3 operator-(Vec3 a, Vec3 b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
EGLIDER_HD Vec3 operator-(Vec3 a) {
  return {-a.x, -a.y, -a.z};
}
EGLIDER_HD Vec3 operator*(double s, Vec3 a) {
  return {s * a.x, s * a.y, s * a.z};
}
EGLIDER_HD Vec3 operator*(Vec3 a, double s) {
  return s * a;
}
EGLIDER_HD Vec3& operator+=(Vec3& a, Vec3 b) {
  a = a + b;
  return a;
}
EGLIDER_HD double dot(Vec3 a, Vec3 b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
EGLIDER_HD Vec3 cross(Vec3 a, Vec3 b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
EGLIDER_HD double norm(Vec3 a) {
  return std::sqrt(dot(a, a));
}
EGLIDER_HD bool all_finite(Vec3 a) {
  return std::isfinite(a.x) && std::isfinite(a.y) && std::isfinite(a.z);
}

// Row-major 3x3 matrix.
struct Mat3 {
  double m[3][3];
};

EGLIDER_HD Vec3 operator*(const Mat3& a, Vec3 v) {
  return {a.m[0][0] * v.x + a.m[0][1] * v.y + a.m[0][2] * v.z,
          a.m[1][0] * v.x + a.m[1][1] * v.y + a.m[1][2] * v.z,
          a.m[2][0] * v.x + a.m[2][1] * v.y + a.m[2][2] * v.z};
}
EGLIDER_HD double trace(const Mat3& a) {
  return a.m[0][0] + a.m[1][1] + a.m[2][2];
}
EGLIDER_HD Mat3 operator*(const Mat3& a, const Mat3& b) {
  Mat3 c{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      c.m[i][j] = a.m[i][0] * b.m[0][j] + a.m[i][1] * b.m[1][j] + a.m[i][2] * b.m[2][j];
  return c;
}
EGLIDER_HD Mat3 transpose(const Mat3& a) {
  Mat3 t{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      t.m[i][j] = a.m[j][i];
  return t;
}
// a^T v without forming the transpose.
EGLIDER_HD Vec3 transpose_times(const Mat3& a, Vec3 v) {
  return {a.m[0][0] * v.x + a.m[1][0] * v.y + a.m[2][0] * v.z,
          a.m[0][1] * v.x + a.m[1][1] * v.y + a.m[2][1] * v.z,
          a.m[0][2] * v.x + a.m[1][2] * v.y + a.m[2][2] * v.z};
}

}  // namespace eglider
