#include <catch2/catch.hpp>

#include "host/base/errors.h"
#include "host/campaign/streamed_run.h"

namespace eglider {
namespace {

TEST_CASE("Shards cover every sample exactly once, in order, sizes within one", "[scale]") {
  for (long long samples : {1LL, 7LL, 3000LL, 10'000'000'000LL}) {
    for (int count : {1, 2, 3, 16, 1000}) {
      long long next = 0, smallest = samples, largest = 0;
      for (int index = 0; index < count; ++index) {
        const SampleRange range = shard_range(samples, index, count);
        REQUIRE(range.first == next);
        next += range.count;
        smallest = std::min(smallest, range.count);
        largest = std::max(largest, range.count);
      }
      REQUIRE(next == samples);
      REQUIRE(largest - smallest <= 1);
    }
  }
}

TEST_CASE("The shard option takes I/N with 0 <= I < N and nothing else", "[scale]") {
  REQUIRE(parse_shard("--shard", "0/1") == std::pair<int, int>{0, 1});
  REQUIRE(parse_shard("--shard", "15/16") == std::pair<int, int>{15, 16});
  for (const char* bad : {"1/1", "-1/4", "4", "a/b", "1/0", "1/4x", "1 /4", ""})
    REQUIRE_THROWS_AS(parse_shard("--shard", bad), InputError);
}

TEST_CASE("The chunk size is a power of two from 64 to 2^22", "[scale]") {
  for (long long good : {64LL, 256LL, 1LL << 20, 1LL << 22})
    REQUIRE_NOTHROW(require_chunk_samples("--chunk-samples", good));
  for (long long bad : {0LL, 32LL, 100LL, 1000LL, (1LL << 22) * 2, -64LL})
    REQUIRE_THROWS_AS(require_chunk_samples("--chunk-samples", bad), InputError);
}

}  // namespace
}  // namespace eglider
