#pragma once
// Suggestions for misspelt names: the closest valid name when it is close enough to be the one
// meant, otherwise the whole list, so that every "unknown X" message says what would be valid.
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace eglider {

std::size_t levenshtein_distance(std::string_view a, std::string_view b);

// "did you mean 'charge'?" or "valid <what>: mass, radius, ..." (what: e.g. "keys in [body]").
std::string suggest_name(std::string_view typed, const std::vector<std::string_view>& valid,
                         std::string_view what);

}  // namespace eglider
