#pragma once
#include <string>

#include <CLI/CLI.hpp>

namespace eglider {

struct CompareOptions {
  std::string campaign_path;
  long long samples = 0;
  std::string texture = "precise";
  bool json = false;
};

void add_compare_command(CLI::App& app, CompareOptions& options);
// Runs the same samples on the CPU and the GPU; exit 1 when they disagree beyond the tolerance
// of the texture mode (docs/results-format.md), 2 when no GPU is available.
int run_compare_command(const CompareOptions& options);

}  // namespace eglider
