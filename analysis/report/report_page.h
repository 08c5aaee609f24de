#pragma once
// The report as one self-contained HTML page (inline SVG and CSS, no scripts, printable) and
// report.json beside it with the same numbers, from a results file and optional analysis files.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/report/report_section.h"

namespace eglider {

struct ReportPage {
  std::string title;     // plain text
  std::string subtitle;  // plain text: where the numbers come from
  // When set, a SYNTHETIC banner at the top of the page says so (plain text).
  bool synthetic = false;
  std::string synthetic_note;
  std::vector<ReportSection> sections;  // ids made unique by the page writer
  nlohmann::ordered_json meta;          // report.json's top-level keys before the sections
};

// Section ids that repeat get "-2", "-3", ...: they are HTML anchors and report.json keys.
void make_section_ids_unique(std::vector<ReportSection>& sections);

std::string render_report_html(const ReportPage& page);
// meta, then "sections": the ids in page order, then one key per section id with its numbers.
nlohmann::ordered_json render_report_json(const ReportPage& page);

// RESULTS with its extension replaced by .html (appended when it has none).
std::string default_report_path(const std::string& results_path);
// The HTML path with its extension replaced by .json.
std::string report_json_path(const std::string& html_path);

struct WrittenReport {
  std::string html_path;
  std::string json_path;
  std::vector<std::string> section_ids;
  nlohmann::ordered_json json;
};

// Reads everything first (InputError naming the file: not an eglider results file, a bad
// analysis file), then writes both files through .partial siblings, so a failure leaves
// neither. An empty html_path means default_report_path(results_path).
WrittenReport write_report(const std::string& results_path,
                           const std::vector<std::string>& analysis_paths,
                           const std::string& html_path = "");

}  // namespace eglider
