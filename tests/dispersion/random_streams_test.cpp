// The counter-based streams: Philox4x64-10 against Random123's published known-answer vectors,
// the exact uniform constructions, and the Latin hypercube permutation.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <vector>

#include "kernels/dispersion/random_streams.h"

namespace eglider {
namespace {

// exact sign of u * n - k (one rounding of the exact value keeps its sign), so stratum
// membership is checked without any rounding of its own.
bool in_stratum(double u, unsigned long long k, unsigned long long n) {
  const double nd = static_cast<double>(n);
  return std::fma(u, nd, -static_cast<double>(k)) >= 0.0 &&
         std::fma(u, nd, -static_cast<double>(k + 1)) < 0.0;
}

TEST_CASE("Philox4x64-10 reproduces Random123's known-answer vectors", "[dispersion]") {
  // kat_vectors of the Random123 distribution: "philox4x64 10 ctr[4] key[2] expected[4]".
  struct Kat {
    Philox::ctr_type counter;
    Philox::key_type key;
    Philox::ctr_type expected;
  };
  const Kat kats[] = {
      {{{0, 0, 0, 0}},
       {{0, 0}},
       {{0x16554d9eca36314cull, 0xdb20fe9d672d0fdcull, 0xd7e772cee186176bull,
         0x7e68b68aec7ba23bull}}},
      {{{~0ull, ~0ull, ~0ull, ~0ull}},
       {{~0ull, ~0ull}},
       {{0x87b092c3013fe90bull, 0x438c3c67be8d0224ull, 0x9cc7d7c69cd777b6ull,
         0xa09caebf594f0ba0ull}}},
      {{{0x243f6a8885a308d3ull, 0x13198a2e03707344ull, 0xa4093822299f31d0ull,
         0x082efa98ec4e6c89ull}},
       {{0x452821e638d01377ull, 0xbe5466cf34e90c6cull}},
       {{0xa528f45403e61d95ull, 0x38c72dbd566e9788ull, 0xa5a1610e72fd18b5ull,
         0x57bd43b5e52b7fe6ull}}},
  };
  for (const Kat& kat : kats) {
    const Philox::ctr_type out = Philox()(kat.counter, kat.key);
    for (int w = 0; w < 4; ++w)
      CHECK(out[w] == kat.expected[w]);
  }
}

TEST_CASE("open uniforms are equispaced in (0, 1), never 0 or 1", "[dispersion]") {
  CHECK(open_uniform(0ull) == std::ldexp(1.0, -53));
  CHECK(open_uniform(~0ull) == 1.0 - std::ldexp(1.0, -53));
  CHECK(open_uniform(1ull << 63) == 0.5 + std::ldexp(1.0, -53));
  CHECK(open_uniform(0xfffull) == open_uniform(0ull));  // the 12 low bits are dropped
  std::mt19937_64 rng(1);
  for (int i = 0; i < 10000; ++i) {
    const double u = open_uniform(rng());
    REQUIRE(u > 0.0);
    REQUIRE(u < 1.0);
  }
}

TEST_CASE("stratified uniforms lie in their stratum exactly, even at its edges", "[dispersion]") {
  const unsigned long long counts[] = {
      1, 2, 3, 7, 1000, 999983, 1ull << 31, (1ull << 40) - 1, 1ull << 40};
  std::mt19937_64 rng(2);
  for (unsigned long long n : counts) {
    const unsigned long long strata[] = {0, n / 3, n / 2, n - 1};
    for (unsigned long long k : strata) {
      const unsigned long long words[] = {0ull, ~0ull, 1ull << 63, rng(), rng()};
      for (unsigned long long word : words) {
        const double u = stratified_uniform(word, k, n);
        INFO("n = " << n << ", k = " << k << ", word = " << word << ", u = " << u);
        REQUIRE(u > 0.0);
        REQUIRE(u < 1.0);
        REQUIRE(in_stratum(u, k, n));
      }
    }
  }
}

TEST_CASE("the LHS permutation is a bijection of 0 to N - 1 for many N", "[dispersion]") {
  const unsigned long long counts[] = {1, 2, 3, 5, 7, 16, 17, 100, 1000, 4097, 10007, 65536};
  for (unsigned long long n : counts) {
    std::vector<int> hits(n, 0);
    for (unsigned long long x = 0; x < n; ++x) {
      const unsigned long long y = permute_index(42, 3, 1, n, x);
      REQUIRE(y < n);
      ++hits[y];
    }
    for (unsigned long long y = 0; y < n; ++y) {
      INFO("n = " << n << ", y = " << y);
      REQUIRE(hits[y] == 1);
    }
  }
}

TEST_CASE("the LHS permutation depends on seed, target and component", "[dispersion]") {
  // A random permutation of 10007 has one fixed point on average and two independent ones
  // agree in about one place; more than 20 would mean the key is ignored.
  const unsigned long long n = 10007;
  int fixed_points = 0, same_seed_change = 0, same_target_change = 0, same_component_change = 0;
  for (unsigned long long x = 0; x < n; ++x) {
    const unsigned long long y = permute_index(42, 3, 1, n, x);
    fixed_points += y == x;
    same_seed_change += y == permute_index(43, 3, 1, n, x);
    same_target_change += y == permute_index(42, 4, 1, n, x);
    same_component_change += y == permute_index(42, 3, 2, n, x);
  }
  CHECK(fixed_points < 20);
  CHECK(same_seed_change < 20);
  CHECK(same_target_change < 20);
  CHECK(same_component_change < 20);
}

TEST_CASE("draw words follow the documented counter and key layout", "[dispersion]") {
  const Philox::ctr_type counter = {{12345, 7, 0, 0}};
  const Philox::key_type key = {{99, kDrawStreamDomain}};
  const Philox::ctr_type expected = Philox()(counter, key);
  const Philox::ctr_type words = draw_words(99, 12345, 7, 0);
  for (int w = 0; w < 4; ++w)
    CHECK(words[w] == expected[w]);
}

}  // namespace
}  // namespace eglider
