#include <catch2/catch.hpp>

#include "host/model/semidefinite_cholesky.h"

namespace eglider {
namespace {

Matrix3 times_transpose(const Matrix3& l) {
  Matrix3 product{};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      for (int k = 0; k < 3; ++k)
        product[i][j] += l[i][k] * l[j][k];
    }
  }
  return product;
}

void check_reconstructs(const Matrix3& a) {
  const std::optional<Matrix3> l = semidefinite_cholesky(a);
  REQUIRE(l.has_value());
  const Matrix3 product = times_transpose(*l);
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j)
      CHECK(product[i][j] == Approx(a[i][j]).margin(1e-15));
  }
}

TEST_CASE("semidefinite Cholesky factors definite and singular covariances", "[campaign]") {
  check_reconstructs({{{4.0, 2.0, 0.0}, {2.0, 3.0, 0.5}, {0.0, 0.5, 1.0}}});
  check_reconstructs({{{1.0, 0.0, 0.0}, {0.0, 0.0, 0.0}, {0.0, 0.0, 1.0}}});  // one axis fixed
  check_reconstructs({{{1.0, 1.0, 0.0}, {1.0, 1.0, 0.0}, {0.0, 0.0, 0.0}}});  // x and y together
  check_reconstructs({{{0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}}});
}

TEST_CASE("semidefinite Cholesky rejects indefinite matrices", "[campaign]") {
  CHECK_FALSE(
      semidefinite_cholesky({{{1.0, 2.0, 0.0}, {2.0, 1.0, 0.0}, {0.0, 0.0, 1.0}}}).has_value());
  CHECK_FALSE(
      semidefinite_cholesky({{{-1.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, {0.0, 0.0, 1.0}}}).has_value());
  // A zero variance with a non-zero covariance: no real random vector has it.
  CHECK_FALSE(
      semidefinite_cholesky({{{0.0, 0.1, 0.0}, {0.1, 1.0, 0.0}, {0.0, 0.0, 1.0}}}).has_value());
}

}  // namespace
}  // namespace eglider
