#pragma once
#include <string>

#include <CLI/CLI.hpp>

namespace eglider {

struct ValidateOptions {
  std::string campaign_path;
};

void add_validate_command(CLI::App& app, ValidateOptions& options);
// Checks the campaign and prints its resolved configuration (defaults filled in) as JSON.
int run_validate_command(const ValidateOptions& options);

}  // namespace eglider
