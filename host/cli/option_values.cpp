#include "host/cli/option_values.h"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>

#include "host/base/atomic_file.h"
#include "host/base/errors.h"
#include "host/base/output_paths.h"
#include "host/model/campaign_choices.h"
#include "host/model/campaign_loader.h"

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

CLI::Validator finite_number_check() {
  return CLI::Validator(
      [](std::string& text) {
        return finite_number(text) ? std::string() : "must be a finite number (got '" + text + "')";
      },
      "FINITE", "finite number");
}

unsigned long long parse_seed(const std::string& option, const std::string& text) {
  std::uint64_t value = 0;
  const char* end = text.data() + text.size();
  // from_chars takes no sign, no spaces and no fraction, and reports overflow instead of
  // clamping it.
  const auto [stop, error] = std::from_chars(text.data(), end, value);
  if (text.empty() || error != std::errc() || stop != end) {
    throw InputError(option + ": must be a whole number from 0 to " +
                     std::to_string(std::numeric_limits<std::uint64_t>::max()) + " (got '" + text +
                     "')");
  }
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

void check_hdf5_output(const std::string& option, const std::string& path,
                       const CampaignSettings& settings) {
  require_writable(path);  // first: a directory is named as one, whatever its extension
  refuse_output_over_inputs(option, path, campaign_input_files(settings));
  require_hdf5_extension(option, path);
}

void add_interpolation_option(CLI::App* command, std::string* value) {
  command
      ->add_option("--interpolation", *value,
                   "Gridded field sampling: tricubic-phi (the analyses' default: E = -grad phi "
                   "of one interpolant) or trilinear-e (E and phi interpolated separately)")
      ->check(CLI::IsMember(choice_list_strings(kFieldInterpolationChoices)));
}

std::optional<FieldInterpolationChoice> interpolation_option(const std::string& name) {
  if (name.empty())
    return std::nullopt;
  return find_choice(kFieldInterpolationChoices, name);
}

BackendChoice backend_option(const std::string& name, BackendChoice campaign_choice) {
  return find_choice(kBackendChoices, name).value_or(campaign_choice);
}

}  // namespace eglider
