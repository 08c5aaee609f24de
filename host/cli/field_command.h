#pragma once
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace eglider {

struct FieldOptions {
  std::string input;
  std::string output;
  std::string vti_output;
  std::string model;
  std::vector<std::string> parameters;  // name=value
  std::string grid = "study";
  std::vector<double> extent;
  double spacing_m = 0.0;
  double body_radius_m = 14.0;
  std::string symmetry;
  std::vector<double> body_center;
  std::vector<double> at;
  bool json = false;
};

// `eglider field generate | info | sample | convert`.
void add_field_command(CLI::App& app, FieldOptions& options);
int run_field_command(const CLI::App& app, const FieldOptions& options);

}  // namespace eglider
