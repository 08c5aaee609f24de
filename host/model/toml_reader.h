#pragma once
// Typed, located access to one table of a campaign file. Every problem becomes an InputError of
// one line, "FILE:LINE: KEY: what is wrong (got VALUE)", naming the dotted key and the line of
// the offending value (or of the table when the key is missing).
#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <toml++/toml.h>

namespace eglider {

// "FILE:LINE: KEY: detail", or "FILE: KEY: detail" when line is 0 (nothing to point at).
[[noreturn]] void throw_campaign_error(const std::string& source, int line, std::string_view key,
                                       std::string_view detail);

// A value as a one-line, TOML-like text for "(got ...)": numbers, "strings", [arrays].
std::string toml_value_text(const toml::node& node);
std::string number_text(double value);
int source_line(const toml::node& node);
// The elements of an array that holds only numbers (integers widened); nullopt for anything else.
// A TOML number as a double: a float as it is, an integer only where a double holds it exactly
// (|i| <= 2^53). Nothing for anything else: not a number, or an integer such as
// 9007199254740993 that a double would silently turn into another value.
std::optional<double> exact_number(const toml::node& node);
// What to say about an integer exact_number refuses.
inline constexpr const char* kInexactIntegerDetail =
    "an integer beyond +-2^53 (9007199254740992) has no exact floating-point value; write it as "
    "a float, e.g. 9.007e15";
std::optional<std::vector<double>> array_numbers(const toml::node& node);
bool all_finite(const std::vector<double>& numbers);

struct KeySpec {
  std::string_view name;
  std::string_view meaning;  // shown when a required key is missing, e.g. "body radius, m"
};

class TomlTableReader {
 public:
  // `table` may be null: the table is absent and every key takes its default. Throws for the
  // first key (in file order) not among `keys`, with a did-you-mean suggestion.
  // `prefix` is prepended to keys in messages ("spacecraft" -> "spacecraft.mass");
  // `valid_label` introduces the list of valid keys ("keys in [spacecraft]"); `noun` is what
  // an unknown key is called ("key", "section").
  TomlTableReader(const toml::table* table, std::string prefix, std::string valid_label,
                  std::string source, std::vector<KeySpec> keys, std::string_view noun = "key");

  bool has(std::string_view key) const;
  const toml::node* node(std::string_view key) const;
  // The value's line, else the table's, else 0.
  int line(std::string_view key) const;
  int table_line() const;
  std::string full_key(std::string_view key) const;
  const std::string& source() const { return source_; }

  std::optional<double> number(std::string_view key) const;
  double number_or(std::string_view key, double fallback) const;
  double required_number(std::string_view key) const;
  std::optional<long long> integer(std::string_view key) const;
  std::optional<std::string> string(std::string_view key) const;
  std::string required_string(std::string_view key) const;
  std::optional<std::array<double, 3>> vector3(std::string_view key) const;
  std::array<double, 3> required_vector3(std::string_view key) const;
  // Index into `names` of the string given; nullopt when the key is absent.
  std::optional<std::size_t> choice(std::string_view key,
                                    const std::vector<std::string_view>& names) const;
  const toml::table* table(std::string_view key) const;
  const toml::array* array_of_tables(std::string_view key) const;

  // Appends "(got VALUE)": the value as written, or `value` marked as the default when absent.
  void check(bool ok, std::string_view key, double value, std::string_view detail) const;
  [[noreturn]] void fail(std::string_view key, std::string_view detail) const;
  [[noreturn]] void fail_missing(std::string_view key, std::string_view why) const;
  [[noreturn]] void fail_missing(std::string_view key) const;
  // Fails naming the key and the element ("element 2", or `where` + "element 2" inside a nested
  // array, e.g. "row 1, ") when `array` holds an integer exact_number refuses; array_numbers
  // alone only says the array is not all numbers.
  void require_exact_elements(std::string_view key, const toml::node& array,
                              std::string_view where = "") const;

 private:
  const KeySpec& spec(std::string_view key) const;
  void reject_unknown_keys(std::string_view noun) const;

  const toml::table* table_;
  std::string prefix_;
  std::string valid_label_;
  std::string source_;
  std::vector<KeySpec> keys_;
};

}  // namespace eglider
