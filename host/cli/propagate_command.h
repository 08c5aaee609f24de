#pragma once
#include <string>

#include <CLI/CLI.hpp>

namespace eglider {

struct PropagateOptions {
  std::string campaign_path;
  bool json = false;
  std::string csv_path;
  long long every = 1;
};

void add_propagate_command(CLI::App& app, PropagateOptions& options);
// Returns the process exit code; InputError propagates to the caller.
int run_propagate_command(const PropagateOptions& options);

}  // namespace eglider
