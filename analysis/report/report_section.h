#pragma once
// One section of the HTML report: its anchor id, heading, HTML body (inline SVG figures, tables)
// and the same numbers for report.json. Campaign sections (report_campaign.h) and analysis
// sections (report_analyses.h) both produce these; report_page.h assembles the page.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace eglider {

struct ReportSection {
  std::string id;     // HTML anchor and report.json key: "summary", "outcomes", "zvc", ...
  std::string title;  // heading text (plain text, escaped by the page writer)
  std::string html;   // body: trusted markup built by eglider (figures, tables, paragraphs)
  nlohmann::ordered_json numbers;  // what the section shows, for scripts
};

}  // namespace eglider
