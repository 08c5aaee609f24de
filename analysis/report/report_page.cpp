#include "analysis/report/report_page.h"

#include <cstdio>
#include <filesystem>
#include <map>

#include "analysis/report/report_analyses.h"
#include "analysis/report/report_campaign.h"
#include "analysis/report/report_html.h"
#include "analysis/report/report_style.h"
#include "build_info.h"
#include "host/base/atomic_file.h"
#include "host/base/errors.h"
#include "host/base/hdf5.h"
#include "host/base/hdf5_probe.h"
#include "host/base/output_paths.h"
#include "host/outputs/results_file_reader.h"

namespace eglider {
namespace {

constexpr const char* kReportFormat = "eglider-report";
constexpr int kReportFormatVersion = 1;

std::string replace_extension(const std::string& path, const char* extension) {
  return std::filesystem::path(path).replace_extension(extension).string();
}

// Analysis files describe their own field: a synthetic one there makes the page synthetic too.
bool analysis_field_synthetic(const std::string& path) {
  try {
    bool synthetic = false;
    read_hdf5_input(path, [&] {
      h5::Handle file = h5::open_file_read(path);
      synthetic = h5::has_attribute(file, "field_synthetic") &&
                  h5::read_double_attribute(file, "field_synthetic") != 0.0;
    });
    return synthetic;
  } catch (const InputError&) {
    return false;  // analysis_sections reports the bad file itself
  }
}

std::string synthetic_note(const CampaignResults& r) {
  const nlohmann::ordered_json source = report::json_at(r.field, {"source"});
  return "the electrostatic field of this campaign was made up by a model (" +
         report::json_text(source) +
         "), not computed from PIC data or measured. The numbers below describe that model, "
         "not the asteroid.";
}

ReportPage build_page(const CampaignResults& r, const std::vector<std::string>& analysis_paths) {
  ReportPage page;
  page.title = "eglider report: " + r.campaign_name();
  page.subtitle = "Results file " + r.path + ", written " + r.created_utc + " by eglider " +
                  r.eglider_version + " (git " + r.git_sha + "); report generated " +
                  utc_timestamp() + " by eglider " + build_info::kVersion + ".";
  page.synthetic = r.field_synthetic;
  if (page.synthetic)
    page.synthetic_note = synthetic_note(r);
  for (const std::string& path : analysis_paths) {
    if (!page.synthetic && analysis_field_synthetic(path)) {
      page.synthetic = true;
      page.synthetic_note = "the field of analysis file " + path +
                            " was made up by a model, not computed from PIC data or measured.";
    }
  }
  page.sections = campaign_sections(r);
  for (ReportSection& section : analysis_sections(analysis_paths, r.path))
    page.sections.push_back(std::move(section));
  make_section_ids_unique(page.sections);
  page.meta["format"] = kReportFormat;
  page.meta["format_version"] = kReportFormatVersion;
  page.meta["title"] = page.title;
  page.meta["results_file"] = r.path;
  page.meta["analysis_files"] = analysis_paths;
  page.meta["field_synthetic"] = page.synthetic;
  page.meta["generated_by"] = {{"eglider_version", build_info::kVersion},
                               {"git_sha", build_info::kGitSha}};
  return page;
}

}  // namespace

void make_section_ids_unique(std::vector<ReportSection>& sections) {
  std::map<std::string, int> seen;
  for (ReportSection& section : sections) {
    const int count = ++seen[section.id];
    if (count > 1)
      section.id += "-" + std::to_string(count);
  }
}

std::string render_report_html(const ReportPage& page) {
  using report::escape_html;
  std::string html =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\"/>\n"
      "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\"/>\n"
      "<meta name=\"generator\" content=\"eglider\"/>\n<title>" +
      escape_html(page.title) + "</title>\n<style>" + report_css() + "</style>\n</head>\n<body>\n";
  html += "<header>\n<h1>" + escape_html(page.title) + "</h1>\n";
  html += report::paragraph(page.subtitle, "subtitle");
  if (page.synthetic) {
    html +=
        "<div class=\"synthetic-banner\" id=\"synthetic-banner\" role=\"note\"><strong>"
        "SYNTHETIC FIELD</strong>: " +
        escape_html(page.synthetic_note) + "</div>\n";
  }
  html += "</header>\n<nav class=\"toc\" aria-label=\"Contents\">\n<h2>Contents</h2>\n<ol>\n";
  for (const ReportSection& section : page.sections) {
    html += "<li><a href=\"#" + escape_html(section.id) + "\">" + escape_html(section.title) +
            "</a></li>\n";
  }
  html += "</ol>\n</nav>\n<main>\n";
  for (const ReportSection& section : page.sections) {
    html += "<section id=\"" + escape_html(section.id) + "\">\n<h2>" + escape_html(section.title) +
            "</h2>\n" + section.html + "</section>\n";
  }
  html += "</main>\n<footer>\n";
  html += report::paragraph("Written by eglider " + std::string(build_info::kVersion) + " (git " +
                            build_info::kGitSha +
                            "). One self-contained file: inline SVG and CSS, nothing fetched. "
                            "The same numbers are in report.json beside it; docs/reports.md "
                            "describes the statistics.");
  return html + "</footer>\n</body>\n</html>\n";
}

nlohmann::ordered_json render_report_json(const ReportPage& page) {
  nlohmann::ordered_json json = page.meta;
  json["sections"] = nlohmann::ordered_json::array();
  for (const ReportSection& section : page.sections)
    json["sections"].push_back(section.id);
  for (const ReportSection& section : page.sections)
    json[section.id] = section.numbers;
  return json;
}

std::string default_report_path(const std::string& results_path) {
  return replace_extension(results_path, ".html");
}

std::string report_json_path(const std::string& html_path) {
  return replace_extension(html_path, ".json");
}

WrittenReport write_report(const std::string& results_path,
                           const std::vector<std::string>& analysis_paths,
                           const std::string& html_path) {
  WrittenReport written;
  written.html_path = html_path.empty() ? default_report_path(results_path) : html_path;
  written.json_path = report_json_path(written.html_path);
  std::vector<InputFile> inputs{{"results file", results_path}};
  for (const std::string& path : analysis_paths)
    inputs.push_back({"analysis file", path});
  refuse_output_over_inputs("report output", written.html_path, inputs);
  refuse_output_over_inputs("report output", written.json_path, inputs);

  const CampaignResults results = read_campaign_results(results_path);
  const ReportPage page = build_page(results, analysis_paths);
  const std::string html = render_report_html(page);
  written.json = render_report_json(page);
  for (const ReportSection& section : page.sections)
    written.section_ids.push_back(section.id);

  AtomicFile html_file(written.html_path);
  AtomicFile json_file(written.json_path);
  html_file.stream() << html;
  // Text from files that is not UTF-8 is replaced rather than failing the whole report.
  json_file.stream() << written.json.dump(2, ' ', false,
                                          nlohmann::ordered_json::error_handler_t::replace)
                     << '\n';
  json_file.commit();
  try {
    html_file.commit();
  } catch (...) {
    std::remove(written.json_path.c_str());
    throw;
  }
  return written;
}

}  // namespace eglider
