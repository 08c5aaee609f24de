#pragma once
// The pieces every report section is built from: escaped text, tables of plain-text cells,
// figures with captions, numbers as people read them. Everything that comes from a file passes
// through escape_html here, so a section's markup is safe by construction.
#include <initializer_list>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/report/plot/plot.h"

namespace eglider::report {

// & < > " ' escaped; control characters become spaces (the same rules as the SVG text).
std::string escape_html(std::string_view text);

// <p>text</p>, escaped; `css_class` (trusted) on the element when given.
std::string paragraph(std::string_view text, std::string_view css_class = "");

struct Table {
  std::string caption;                         // plain text; none when empty
  std::vector<std::string> header;             // plain text
  std::vector<std::vector<std::string>> rows;  // plain text, escaped when rendered
  std::vector<bool> numeric;  // per column: right-aligned figures; missing entries: text
};
std::string render_table(const Table& table);

// A two-column table of labels and values, for settings.
std::string key_value_table(const std::vector<std::pair<std::string, std::string>>& rows,
                            std::string_view caption = "");

// The figure as inline SVG inside <figure>, with its caption (plain text) as <figcaption>.
std::string figure(const plot::Figure& figure, std::string_view caption);

// plot::format_number with `significant` digits; NaN and infinities read "undefined".
std::string number(double value, int significant = 4);
// 0.6615 -> "66.15 %".
std::string percent(double fraction, int decimals = 2);
// [low, high] as "[0.6405, 0.6819]".
std::string interval(double low, double high, int significant = 4);

// report.json has no NaN: undefined numbers are null.
nlohmann::ordered_json json_number(double value);

// A JSON value (from resolved_json or the field description) as display text: numbers in 6
// significant digits, arrays as "[a, b, c]", null as "none".
std::string json_text(const nlohmann::ordered_json& value);
// root[path[0]][path[1]]...; null when any key is missing.
nlohmann::ordered_json json_at(const nlohmann::ordered_json& root,
                               std::initializer_list<const char*> path);
// json_at as a number; NaN when missing or not a number.
double json_double(const nlohmann::ordered_json& root, std::initializer_list<const char*> path);

// One colour per outcome code, the same in every figure: held blue, lost_hold orange, impact
// vermillion, escape reddish purple, left_field sky blue, nonfinite black, integrator_failure
// yellow (Okabe-Ito).
plot::Color outcome_color(int outcome);

}  // namespace eglider::report
