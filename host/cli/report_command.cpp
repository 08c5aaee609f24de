#include "host/cli/report_command.h"

#include <iostream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "analysis/report/report_page.h"
#include "host/cli/cli.h"

namespace eglider {

void add_report_command(CLI::App& app, ReportOptions& o) {
  CLI::App* cmd = app.add_subcommand(
      "report", "Write a self-contained HTML report (and report.json) of a results file");
  cmd->add_option("results", o.results_path, "Results file of eglider run or compare --out")
      ->required();
  cmd->add_option("--out", o.out, "HTML file (default: the results file with .html)");
  cmd->add_option("--analysis", o.analysis_paths,
                  "Analysis outputs to add (eglider zvc, hover, equilibria --out); repeatable");
  cmd->add_flag("--json", o.json, "Print what was written as one JSON object");
}

int run_report_command(const ReportOptions& o) {
  const WrittenReport report = write_report(o.results_path, o.analysis_paths, o.out);
  const nlohmann::ordered_json& outcomes = report.json["outcomes"];
  if (o.json) {
    nlohmann::ordered_json json;
    json["html"] = report.html_path;
    json["json"] = report.json_path;
    json["sections"] = report.section_ids;
    json["hold_probability"] = outcomes["hold_probability"];
    json["hold_probability_ci95"] = outcomes["hold_probability_ci95"];
    json["field_synthetic"] = report.json["field_synthetic"];
    std::cout << json.dump(2) << '\n';
    return kExitSuccess;
  }
  std::string sections;
  for (const std::string& id : report.section_ids)
    sections += (sections.empty() ? "" : ", ") + id;
  std::cout << fmt::format("report    {}\n", report.html_path)
            << fmt::format("json      {}\n", report.json_path)
            << fmt::format("sections  {}\n", sections);
  return kExitSuccess;
}

}  // namespace eglider
