#pragma once
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace eglider {

struct MergeOptions {
  std::vector<std::string> shards;
  std::string out;
  bool json = false;
  std::string command_line;
};

void add_merge_command(CLI::App& app, MergeOptions& options);
int run_merge_command(const MergeOptions& options);

}  // namespace eglider
