#pragma once
#include <string>

#include <CLI/CLI.hpp>

namespace eglider {

struct CompareOptions {
  std::string campaign_path;
  long long samples = 0;
  std::string texture = "precise";
  bool json = false;
  std::string out;           // --out: the GPU run's results file plus /comparison
  std::string command_line;  // argv, shell-quoted: recorded in that file
};

void add_compare_command(CLI::App& app, CompareOptions& options);
// Runs the same samples on the CPU and the GPU; exit 1 when they disagree beyond the tolerance
// of the texture mode (docs/results-format.md), 2 when no GPU is available. With --out, also
// writes the GPU run's results file with a /comparison group (comparison_group.h).
int run_compare_command(const CompareOptions& options);

}  // namespace eglider
