#include "host/base/did_you_mean.h"

#include <algorithm>
#include <numeric>

namespace eglider {

std::size_t levenshtein_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> previous(b.size() + 1);
  std::vector<std::size_t> current(b.size() + 1);
  std::iota(previous.begin(), previous.end(), std::size_t{0});
  for (std::size_t i = 1; i <= a.size(); ++i) {
    current[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t substitution = previous[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      current[j] = std::min({previous[j] + 1, current[j - 1] + 1, substitution});
    }
    std::swap(previous, current);
  }
  return previous[b.size()];
}

std::string suggest_name(std::string_view typed, const std::vector<std::string_view>& valid,
                         std::string_view what) {
  // A third of the name may be wrong (two letters of "charge"), at least one letter.
  const std::size_t max_distance = std::max<std::size_t>(1, typed.size() / 3);
  std::string_view best;
  std::size_t best_distance = max_distance + 1;
  for (std::string_view name : valid) {
    const std::size_t distance = levenshtein_distance(typed, name);
    if (distance < best_distance) {
      best = name;
      best_distance = distance;
    }
  }
  if (best_distance <= max_distance)
    return "did you mean '" + std::string(best) + "'?";

  std::string list = "valid " + std::string(what) + ": ";
  for (std::size_t i = 0; i < valid.size(); ++i) {
    if (i > 0)
      list += ", ";
    list += valid[i];
  }
  return list;
}

}  // namespace eglider
