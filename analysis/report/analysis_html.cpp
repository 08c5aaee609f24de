#include "analysis/report/analysis_html.h"

#include "analysis/report/report_html.h"

namespace eglider {
namespace {

// A string member of a JSON object from a file, or `fallback` when absent or not a string.
std::string text_of(const nlohmann::json& object, const char* key, const char* fallback) {
  return object.is_object() && object.contains(key) && object[key].is_string()
             ? object[key].get<std::string>()
             : fallback;
}

}  // namespace

std::string ranges_text(const std::vector<std::array<double, 2>>& ranges_m) {
  if (ranges_m.empty()) {
    return "none";
  }
  std::string text;
  for (const auto& range : ranges_m) {
    text += (text.empty() ? "[" : ", [") + report::number(range[0]) + ", " +
            report::number(range[1]) + "] m";
  }
  return text;
}

std::string provenance_html(const AnalysisFileInfo& info) {
  using report::escape_html;
  std::string html = "<p class=\"source\">From <code>" + escape_html(info.path) + "</code> (" +
                     escape_html(info.format) + "), written by eglider " +
                     escape_html(info.eglider_version) + " (git " + escape_html(info.git_sha) +
                     ") at " + escape_html(info.created_utc) + ".";
  if (info.field.is_object()) {
    const std::string source = text_of(info.field, "source", "unknown");
    const std::string provenance = text_of(info.field, "provenance", "");
    html += " Field: <code>" + escape_html(source) + "</code>" +
            (provenance.empty() ? "" : " (" + escape_html(provenance) + ")") + ".";
  }
  if (info.field_synthetic) {
    const std::string note = text_of(info.field, "note", "");
    // The field's own note says SYNTHETIC already; without one, say it here.
    html += " <strong class=\"synthetic\">" +
            (note.empty() ? std::string("SYNTHETIC field: not PIC data") : escape_html(note)) +
            "</strong>";
  }
  return html + "</p>\n";
}

}  // namespace eglider
