#include "host/model/toml_reader.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>

#include <fmt/format.h>

#include "host/base/did_you_mean.h"
#include "host/base/errors.h"

namespace eglider {
namespace {

constexpr std::size_t kMaxValueTextLength = 120;

std::string quoted(std::string_view text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (c == '\n') {
      out += "\\n";
    } else {
      out += c;
    }
  }
  return out + "\"";
}

std::string full_value_text(const toml::node& node) {
  if (const auto* s = node.as_string())
    return quoted(s->get());
  if (const auto* i = node.as_integer())
    return std::to_string(i->get());
  if (const auto* f = node.as_floating_point())
    return number_text(f->get());
  if (const auto* b = node.as_boolean())
    return b->get() ? "true" : "false";
  if (const auto* a = node.as_array()) {
    std::string text = "[";
    for (std::size_t i = 0; i < a->size(); ++i) {
      if (i > 0)
        text += ", ";
      text += full_value_text(*a->get(i));
    }
    return text + "]";
  }
  if (node.is_table())
    return "a table";
  return "a date/time";
}

bool is_array_of_tables(const toml::node& node) {
  const auto* array = node.as_array();
  if (array == nullptr)
    return false;
  for (const auto& element : *array) {
    if (!element.is_table())
      return false;
  }
  return true;
}

}  // namespace

void throw_campaign_error(const std::string& source, int line, std::string_view key,
                          std::string_view detail) {
  const std::string where = line > 0 ? fmt::format("{}:{}", source, line) : source;
  throw InputError(fmt::format("{}: {}: {}", where, key, detail));
}

std::string number_text(double value) {
  return fmt::format("{}", value);
}

std::string toml_value_text(const toml::node& node) {
  std::string text = full_value_text(node);
  if (text.size() > kMaxValueTextLength)
    text = text.substr(0, kMaxValueTextLength - 3) + "...";
  return text;
}

std::optional<double> exact_number(const toml::node& node) {
  constexpr std::int64_t kLargestExactInteger = std::int64_t{1} << 53;
  if (const auto* f = node.as_floating_point())
    return f->get();
  if (const auto* i = node.as_integer()) {
    const std::int64_t value = i->get();
    if (value >= -kLargestExactInteger && value <= kLargestExactInteger)
      return static_cast<double>(value);
  }
  return std::nullopt;
}

std::optional<std::vector<double>> array_numbers(const toml::node& node) {
  const auto* array = node.as_array();
  if (array == nullptr)
    return std::nullopt;
  std::vector<double> numbers;
  for (const auto& element : *array) {
    const std::optional<double> number = exact_number(element);
    if (!number)
      return std::nullopt;
    numbers.push_back(*number);
  }
  return numbers;
}

bool all_finite(const std::vector<double>& numbers) {
  return std::all_of(numbers.begin(), numbers.end(), [](double x) { return std::isfinite(x); });
}

int source_line(const toml::node& node) {
  return static_cast<int>(node.source().begin.line);
}

TomlTableReader::TomlTableReader(const toml::table* table, std::string prefix,
                                 std::string valid_label, std::string source,
                                 std::vector<KeySpec> keys, std::string_view noun)
    : table_(table),
      prefix_(std::move(prefix)),
      valid_label_(std::move(valid_label)),
      source_(std::move(source)),
      keys_(std::move(keys)) {
  reject_unknown_keys(noun);
}

void TomlTableReader::reject_unknown_keys(std::string_view noun) const {
  if (table_ == nullptr)
    return;
  const toml::key* first_unknown = nullptr;
  for (const auto& entry : *table_) {
    // A named reference, not a structured binding: clang before 16 cannot capture bindings.
    const toml::key& key = entry.first;
    const bool known = std::any_of(keys_.begin(), keys_.end(),
                                   [&](const KeySpec& spec) { return spec.name == key.str(); });
    if (!known && (first_unknown == nullptr ||
                   key.source().begin.line < first_unknown->source().begin.line)) {
      first_unknown = &key;
    }
  }
  if (first_unknown == nullptr)
    return;

  std::vector<std::string_view> names;
  for (const KeySpec& spec : keys_)
    names.push_back(spec.name);
  throw_campaign_error(
      source_, static_cast<int>(first_unknown->source().begin.line), full_key(first_unknown->str()),
      fmt::format("unknown {}; {}", noun, suggest_name(first_unknown->str(), names, valid_label_)));
}

const KeySpec& TomlTableReader::spec(std::string_view key) const {
  for (const KeySpec& spec : keys_) {
    if (spec.name == key)
      return spec;
  }
  throw std::logic_error("campaign loader reads undeclared key '" + full_key(key) + "'");
}

bool TomlTableReader::has(std::string_view key) const {
  return node(key) != nullptr;
}

const toml::node* TomlTableReader::node(std::string_view key) const {
  spec(key);
  return table_ != nullptr ? table_->get(key) : nullptr;
}

int TomlTableReader::line(std::string_view key) const {
  const toml::node* value = node(key);
  return value != nullptr ? source_line(*value) : table_line();
}

int TomlTableReader::table_line() const {
  return table_ != nullptr ? source_line(*table_) : 0;
}

std::string TomlTableReader::full_key(std::string_view key) const {
  return prefix_.empty() ? std::string(key) : prefix_ + "." + std::string(key);
}

std::optional<double> TomlTableReader::number(std::string_view key) const {
  const toml::node* value = node(key);
  if (value == nullptr)
    return std::nullopt;
  if (!value->is_number())
    fail(key, "expected a number");
  const std::optional<double> exact = exact_number(*value);
  if (!exact)
    fail(key, kInexactIntegerDetail);
  const double number = *exact;
  if (!std::isfinite(number))
    fail(key, "must be a finite number");
  return number;
}

double TomlTableReader::number_or(std::string_view key, double fallback) const {
  return number(key).value_or(fallback);
}

double TomlTableReader::required_number(std::string_view key) const {
  const std::optional<double> value = number(key);
  if (!value)
    fail_missing(key);
  return *value;
}

std::optional<long long> TomlTableReader::integer(std::string_view key) const {
  const toml::node* value = node(key);
  if (value == nullptr)
    return std::nullopt;
  if (!value->is_integer())
    fail(key, "expected an integer (no decimal point or exponent)");
  return value->as_integer()->get();
}

std::optional<std::string> TomlTableReader::string(std::string_view key) const {
  const toml::node* value = node(key);
  if (value == nullptr)
    return std::nullopt;
  if (!value->is_string())
    fail(key, "expected a string");
  return value->as_string()->get();
}

std::string TomlTableReader::required_string(std::string_view key) const {
  const std::optional<std::string> value = string(key);
  if (!value)
    fail_missing(key);
  return *value;
}

void TomlTableReader::require_exact_elements(std::string_view key, const toml::node& array,
                                             std::string_view where) const {
  const auto* elements = array.as_array();
  if (elements == nullptr)
    return;
  for (std::size_t i = 0; i < elements->size(); ++i) {
    const toml::node& element = *elements->get(i);
    if (element.is_integer() && !exact_number(element))
      fail(key, fmt::format("{}element {}: {}", where, i, kInexactIntegerDetail));
  }
}

std::optional<std::array<double, 3>> TomlTableReader::vector3(std::string_view key) const {
  const toml::node* value = node(key);
  if (value == nullptr)
    return std::nullopt;
  require_exact_elements(key, *value);
  const std::optional<std::vector<double>> numbers = array_numbers(*value);
  if (!numbers || numbers->size() != 3)
    fail(key, "expected an array of 3 numbers");
  if (!all_finite(*numbers))
    fail(key, "every component must be a finite number");
  return std::array<double, 3>{(*numbers)[0], (*numbers)[1], (*numbers)[2]};
}

std::array<double, 3> TomlTableReader::required_vector3(std::string_view key) const {
  const std::optional<std::array<double, 3>> value = vector3(key);
  if (!value)
    fail_missing(key);
  return *value;
}

std::optional<std::size_t> TomlTableReader::choice(
    std::string_view key, const std::vector<std::string_view>& names) const {
  const std::optional<std::string> value = string(key);
  if (!value)
    return std::nullopt;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == *value)
      return i;
  }
  std::string valid;
  for (std::size_t i = 0; i < names.size(); ++i) {
    valid += fmt::format("{}\"{}\"", i > 0 ? ", " : "", names[i]);
  }
  fail(key, names.size() == 1 ? "must be " + valid : "must be one of " + valid);
}

const toml::table* TomlTableReader::table(std::string_view key) const {
  const toml::node* value = node(key);
  if (value == nullptr)
    return nullptr;
  if (!value->is_table())
    fail(key, fmt::format("expected a table, written [{}]", full_key(key)));
  return value->as_table();
}

const toml::array* TomlTableReader::array_of_tables(std::string_view key) const {
  const toml::node* value = node(key);
  if (value == nullptr)
    return nullptr;
  if (!is_array_of_tables(*value)) {
    fail(key, fmt::format("expected an array of tables, each written [[{}]]", full_key(key)));
  }
  return value->as_array();
}

void TomlTableReader::check(bool ok, std::string_view key, double value,
                            std::string_view detail) const {
  if (ok)
    return;
  if (has(key))
    fail(key, detail);
  throw_campaign_error(source_, line(key), full_key(key),
                       fmt::format("{} (got {}, the default)", detail, number_text(value)));
}

void TomlTableReader::fail(std::string_view key, std::string_view detail) const {
  const toml::node* value = node(key);
  const std::string got = value != nullptr ? " (got " + toml_value_text(*value) + ")" : "";
  throw_campaign_error(source_, line(key), full_key(key), std::string(detail) + got);
}

void TomlTableReader::fail_missing(std::string_view key, std::string_view why) const {
  throw_campaign_error(source_, table_line(), full_key(key),
                       fmt::format("required key missing ({})", why));
}

void TomlTableReader::fail_missing(std::string_view key) const {
  fail_missing(key, spec(key).meaning);
}

}  // namespace eglider
