#include <catch2/catch.hpp>

#include "host/base/did_you_mean.h"

namespace eglider {
namespace {

TEST_CASE("levenshtein distance counts single-character edits", "[campaign]") {
  CHECK(levenshtein_distance("", "") == 0);
  CHECK(levenshtein_distance("mass", "mass") == 0);
  CHECK(levenshtein_distance("", "mass") == 4);
  CHECK(levenshtein_distance("chrage", "charge") == 2);
  CHECK(levenshtein_distance("radus", "radius") == 1);
  CHECK(levenshtein_distance("kitten", "sitting") == 3);
}

TEST_CASE("suggest_name offers a close name, else the whole list", "[campaign]") {
  const std::vector<std::string_view> keys{"mass", "radius", "charge"};
  CHECK(suggest_name("chrage", keys, "keys in [spacecraft]") == "did you mean 'charge'?");
  CHECK(suggest_name("radiu", keys, "keys in [spacecraft]") == "did you mean 'radius'?");
  CHECK(suggest_name("colour", keys, "keys in [spacecraft]") ==
        "valid keys in [spacecraft]: mass, radius, charge");
}

}  // namespace
}  // namespace eglider
