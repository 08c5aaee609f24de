#pragma once
#include <string>

#include <CLI/CLI.hpp>

namespace eglider {

struct RunOptions {
  std::string campaign_path;  // empty: the built-in default campaign
  std::string backend;        // empty: the campaign's
  long long samples = 0;      // 0: the campaign's
  std::string seed;           // empty: the campaign's; else parse_seed
  std::string out;
  int threads = 0;
  std::string texture = "precise";
  long long trajectories = 0;
  long long trajectory_every = 10;
  bool json = false;
  bool quiet = false;
  bool no_report = false;       // --no-report: results file only
  bool resume = false;          // --resume: go on from the last chunk committed to --out
  std::string shard;            // --shard I/N; empty: all samples
  long long chunk_samples = 0;  // --chunk-samples; 0: the default
  std::string command_line;     // argv, shell-quoted: recorded in the results file
};

void add_run_command(CLI::App& app, RunOptions& options);
int run_run_command(const RunOptions& options);

}  // namespace eglider
