#pragma once
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace eglider {

struct HoverOptions {
  std::string campaign_path;
  std::optional<double> from_m;  // default: the field's domain along x
  std::optional<double> to_m;
  int points = 241;
  std::vector<std::string> sweeps;  // "radius=R1,R2,..." or "distance_au=D1,D2,..."
  bool json = false;
  std::string interpolation;  // --interpolation; empty: the analyses' default
  std::string out;
  std::string plasma_scaling;  // "none" or "solar-wind"; empty: the campaign's field.plasma_scaling
};

// `eglider hover CAMPAIGN.toml`: the Q/M that hovers on the sub-solar line, its stability, and
// its sensitivity to the spacecraft radius and the heliocentric distance.
void add_hover_command(CLI::App& app, HoverOptions& options);
int run_hover_command(const HoverOptions& options);

}  // namespace eglider
