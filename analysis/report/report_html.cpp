#include "analysis/report/report_html.h"

#include <cmath>

#include <fmt/format.h>

#include "analysis/report/plot/svg_text.h"

namespace eglider::report {

std::string escape_html(std::string_view text) {
  return plot::escape_xml(text);
}

std::string paragraph(std::string_view text, std::string_view css_class) {
  const std::string open =
      css_class.empty() ? "<p>" : "<p class=\"" + std::string(css_class) + "\">";
  return open + escape_html(text) + "</p>\n";
}

std::string render_table(const Table& table) {
  const auto cell = [&](const char* tag, std::size_t column, const std::string& text) {
    const bool numeric = column < table.numeric.size() && table.numeric[column];
    return std::string("<") + tag + (numeric ? " class=\"num\">" : ">") + escape_html(text) + "</" +
           tag + ">";
  };
  std::string html = "<table>";
  if (!table.caption.empty())
    html += "<caption>" + escape_html(table.caption) + "</caption>";
  if (!table.header.empty()) {
    html += "<thead><tr>";
    for (std::size_t c = 0; c < table.header.size(); ++c)
      html += cell("th", c, table.header[c]);
    html += "</tr></thead>";
  }
  html += "<tbody>";
  for (const std::vector<std::string>& row : table.rows) {
    html += "<tr>";
    for (std::size_t c = 0; c < row.size(); ++c)
      html += cell("td", c, row[c]);
    html += "</tr>";
  }
  return html + "</tbody></table>\n";
}

std::string key_value_table(const std::vector<std::pair<std::string, std::string>>& rows,
                            std::string_view caption) {
  std::string html = "<table class=\"settings\">";
  if (!caption.empty())
    html += "<caption>" + escape_html(caption) + "</caption>";
  html += "<tbody>";
  for (const auto& [label, value] : rows)
    html += "<tr><th scope=\"row\">" + escape_html(label) + "</th><td>" + escape_html(value) +
            "</td></tr>";
  return html + "</tbody></table>\n";
}

std::string figure(const plot::Figure& figure, std::string_view caption) {
  return "<figure>" + plot::render_svg(figure) + "<figcaption>" + escape_html(caption) +
         "</figcaption></figure>\n";
}

std::string number(double value, int significant) {
  if (!std::isfinite(value))
    return "undefined";
  return plot::format_number(value, significant);
}

std::string percent(double fraction, int decimals) {
  if (!std::isfinite(fraction))
    return "undefined";
  return fmt::format("{:.{}f} %", 100.0 * fraction, decimals);
}

std::string interval(double low, double high, int significant) {
  return "[" + number(low, significant) + ", " + number(high, significant) + "]";
}

nlohmann::ordered_json json_number(double value) {
  return std::isfinite(value) ? nlohmann::ordered_json(value) : nlohmann::ordered_json(nullptr);
}

std::string json_text(const nlohmann::ordered_json& value) {
  if (value.is_null())
    return "none";
  if (value.is_string())
    return value.get<std::string>();
  if (value.is_boolean())
    return value.get<bool>() ? "true" : "false";
  if (value.is_number())
    return number(value.get<double>(), 6);
  if (value.is_array()) {
    std::string text = "[";
    for (std::size_t i = 0; i < value.size(); ++i)
      text += (i ? ", " : "") + json_text(value[i]);
    return text + "]";
  }
  std::string text = "{";
  bool first = true;
  for (const auto& [key, item] : value.items()) {
    text += (first ? "" : ", ") + key + " = " + json_text(item);
    first = false;
  }
  return text + "}";
}

nlohmann::ordered_json json_at(const nlohmann::ordered_json& root,
                               std::initializer_list<const char*> path) {
  const nlohmann::ordered_json* node = &root;
  for (const char* key : path) {
    if (!node->is_object() || !node->contains(key))
      return nullptr;
    node = &(*node)[key];
  }
  return *node;
}

double json_double(const nlohmann::ordered_json& root, std::initializer_list<const char*> path) {
  const nlohmann::ordered_json value = json_at(root, path);
  return value.is_number() ? value.get<double>() : std::nan("");
}

plot::Color outcome_color(int outcome) {
  constexpr int kPaletteIndex[] = {0, 1, 3, 4, 5, 7, 6};
  constexpr int kCount = sizeof kPaletteIndex / sizeof kPaletteIndex[0];
  return plot::okabe_ito(outcome >= 0 && outcome < kCount ? kPaletteIndex[outcome] : 7);
}

}  // namespace eglider::report
