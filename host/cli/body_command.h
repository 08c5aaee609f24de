#pragma once
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace eglider {

struct BodyOptions {
  std::string shape = "ellipsoid";
  std::vector<double> semi_axes{20.0, 12.0, 10.0};
  std::vector<double> lobe1{12.0, 10.0, 9.0};
  std::vector<double> lobe2{9.0, 8.0, 7.0};
  double separation_m = 16.0;
  int rings = 32;
  int segments = 32;
  std::string output;
  std::string input;
  std::string units = "m";
  double density_kg_m3 = 0.0;
  bool json = false;
};

// `eglider body generate | info`: shape models eglider writes itself, and what a shape file holds.
void add_body_command(CLI::App& app, BodyOptions& options);
int run_body_command(const CLI::App& app, const BodyOptions& options);

}  // namespace eglider
