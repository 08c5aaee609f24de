#include "host/cli/option_values.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "host/model/campaign_choices.h"

namespace eglider {

std::optional<double> finite_number(const std::string& text) {
  if (text.empty())
    return std::nullopt;
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || errno != 0 || !std::isfinite(value))
    return std::nullopt;
  return value;
}

std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    parts.push_back(
        text.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos)
      return parts;
    start = comma + 1;
  }
}

BackendChoice backend_option(const std::string& name, BackendChoice campaign_choice) {
  return find_choice(kBackendChoices, name).value_or(campaign_choice);
}

}  // namespace eglider
