#pragma once
// Counter-based random numbers for the dispersion draws: every number is a pure function of
// (seed, sample index, target, component), so a draw does not depend on which thread, batch or
// backend computes it, nor on the order the samples are drawn in. docs/dispersions.md gives the
// stream layout.
#include <Random123/philox.h>

#include "kernels/physics/hd.h"

namespace eglider {

using Philox = r123::Philox4x64_R<10>;

// Second key word of each stream family, so the draw words and the permutation rounds never
// share a Philox block even for equal counters ("egldrw01", "egllhs01" in ASCII).
constexpr unsigned long long kDrawStreamDomain = 0x65676c6472773031ull;
constexpr unsigned long long kPermutationStreamDomain = 0x65676c6c68733031ull;

// Four 64-bit words for one target of one sample: word c drives component c. Counter
// {sample, target, block, 0}; block is 0 for every current draw (a distribution that ever needs
// more than four words per sample takes block 1, 2, ... and leaves the others' words alone).
EGLIDER_HD Philox::ctr_type draw_words(unsigned long long seed, long long sample_index, int target,
                                       unsigned long long block) {
  const Philox::ctr_type counter = {{static_cast<unsigned long long>(sample_index),
                                     static_cast<unsigned long long>(target), block, 0ull}};
  const Philox::key_type key = {{seed, kDrawStreamDomain}};
  return Philox()(counter, key);
}

// Bits needed to number n values: the least b with 2^b >= n.
EGLIDER_HD int bits_for_count(unsigned long long n) {
  int b = 0;
  while (b < 64 && (1ull << b) < n)
    ++b;
  return b;
}

// A uniform in stratum k of n, ((k + V) / n with V in (0, 1)), built exactly: with m = 52 - b
// (b = bits_for_count(n)) random bits j from the top of `word`,
//   u = (2 (k 2^m + j) + 1) / (n 2^(m + 1)).
// Numerator and denominator are integers below 2^53, so both convert exactly and u is one
// correctly rounded division; its exact value lies at least 2^-53 inside the stratum, more than
// the rounding error, so u is in [k/n, (k + 1)/n) and in (0, 1) exactly. n = 1, k = 0 gives the
// plain uniform (j + 1/2) 2^-52 on 2^52 equispaced points, symmetric about 1/2, never 0 or 1.
// Requires 1 <= n <= 2^40 and k < n.
EGLIDER_HD double stratified_uniform(unsigned long long word, unsigned long long k,
                                     unsigned long long n) {
  const int m = 52 - bits_for_count(n);
  const unsigned long long j = word >> (64 - m);
  const double numerator = static_cast<double>(2ull * ((k << m) + j) + 1ull);
  const double denominator = static_cast<double>(n << (m + 1));
  return numerator / denominator;
}

EGLIDER_HD double open_uniform(unsigned long long word) {
  return stratified_uniform(word, 0, 1);
}

// One keyed round function of the permutation below.
EGLIDER_HD unsigned long long permutation_round(unsigned long long seed, int target, int component,
                                                int round, unsigned long long half) {
  const Philox::ctr_type counter = {{half, static_cast<unsigned long long>(round),
                                     static_cast<unsigned long long>(target),
                                     static_cast<unsigned long long>(component)}};
  const Philox::key_type key = {{seed, kPermutationStreamDomain}};
  return Philox()(counter, key)[0];
}

// A pseudo-random bijection of [0, n), keyed by (seed, target, component): a four-round Feistel
// network on b = bits_for_count(n) bits (halves of ceil(b/2) and floor(b/2) bits, swapped each
// round, which keeps every round invertible), iterated until it lands in [0, n) ("cycle
// walking": the cycle through x < n must return below n, and since 2^b < 2n it takes fewer than
// two steps on average). Counter-based and stateless, so any one sample's stratum is computed
// alone. Requires 1 <= n <= 2^40 and x < n.
EGLIDER_HD unsigned long long permute_index(unsigned long long seed, int target, int component,
                                            unsigned long long n, unsigned long long x) {
  const int b = bits_for_count(n);
  if (b == 0)
    return 0;
  do {
    int left_bits = (b + 1) / 2;
    int right_bits = b / 2;
    unsigned long long left = x >> right_bits;
    unsigned long long right = x & ((1ull << right_bits) - 1ull);
    for (int round = 0; round < 4; ++round) {
      const unsigned long long mixed =
          left ^
          (permutation_round(seed, target, component, round, right) & ((1ull << left_bits) - 1ull));
      left = right;
      right = mixed;
      const int swapped = left_bits;
      left_bits = right_bits;
      right_bits = swapped;
    }
    x = (left << right_bits) | right;
  } while (x >= n);
  return x;
}

}  // namespace eglider
