// The reproducibility section: what wrote the results, when, and the exact command to rerun.
#include <fmt/format.h>

#include "analysis/report/report_campaign.h"
#include "analysis/report/report_html.h"
#include "host/base/shell_quote.h"

namespace eglider {
namespace {

// For files without a recorded command line: a command that reruns the same samples.
std::string equivalent_command(const CampaignResults& r) {
  std::string command = "eglider run";
  if (!r.source_path.empty() && r.source_path.front() != '<')  // not "<built-in default>"
    command += " " + shell_quote(r.source_path);
  command += fmt::format(" --samples {} --seed {} --backend {}", r.samples(), shell_quote(r.seed),
                         shell_quote(r.backend));
  return command;
}

}  // namespace

ReportSection reproducibility_section(const CampaignResults& r) {
  ReportSection s;
  s.id = "reproducibility";
  s.title = "Reproducibility";
  const std::string field_file = report::json_text(report::json_at(r.resolved, {"field", "file"}));
  const std::string provenance = report::json_text(report::json_at(r.field, {"provenance"})) +
                                 (field_file == "none" ? "" : "; file " + field_file);
  s.html += report::key_value_table(
      {{"seed", r.seed},
       {"eglider version", r.eglider_version},
       {"git commit", r.git_sha},
       {"created (UTC)", r.created_utc},
       {"backend", r.backend + " (" + r.device + ")"},
       {"results file", r.path},
       {"campaign file", r.source_path},
       {"field source", report::json_text(report::json_at(r.field, {"source"}))},
       {"field provenance", provenance}});
  const std::string command = r.command_line.empty() ? equivalent_command(r) : r.command_line;
  s.html += report::paragraph(r.command_line.empty()
                                  ? "The file records no command line; this command reruns the "
                                    "same samples (same campaign file, seed and sample count):"
                                  : "The command that wrote this file (run it from the same "
                                    "directory; the draws depend only on the seed, the sample "
                                    "index and the campaign, not on the backend or thread count):");
  s.html += "<pre class=\"command\"><code>" + report::escape_html(command) + "</code></pre>\n";
  if (!r.source_toml.empty()) {
    s.html += report::paragraph("The campaign file as it was when the run started:");
    s.html += "<pre class=\"toml\"><code>" + report::escape_html(r.source_toml) + "</code></pre>\n";
  }
  s.numbers["seed"] = r.seed;
  s.numbers["eglider_version"] = r.eglider_version;
  s.numbers["git_sha"] = r.git_sha;
  s.numbers["created_utc"] = r.created_utc;
  s.numbers["command_line"] = r.command_line.empty() ? nlohmann::ordered_json(nullptr)
                                                     : nlohmann::ordered_json(r.command_line);
  s.numbers["rerun_command"] = command;
  s.numbers["results_file"] = r.path;
  s.numbers["campaign_file"] = r.source_path;
  s.numbers["field_provenance"] = provenance;
  return s;
}

}  // namespace eglider
