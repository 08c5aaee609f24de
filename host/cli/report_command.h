#pragma once
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace eglider {

struct ReportOptions {
  std::string results_path;
  std::string out;  // empty: the results path with .html
  std::vector<std::string> analysis_paths;
  bool json = false;
};

void add_report_command(CLI::App& app, ReportOptions& options);
// Writes the HTML report and report.json beside it (docs/reports.md); exit 2 for a file that is
// not an eglider results file (nothing written).
int run_report_command(const ReportOptions& options);

}  // namespace eglider
