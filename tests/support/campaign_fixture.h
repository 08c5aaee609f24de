#pragma once
// Campaign TOML for tests: a minimal valid campaign that each test changes only where it matters,
// written with a fixed layout so that the line numbers in the loader's messages can be predicted.
//
//   CampaignToml campaign = CampaignToml::minimal();
//   campaign.set("propagation", "duration", 3600.0)
//       .set("field", {{"source", "uniform"}, {"uniform", {0.1, 0.0, 0.0}}})
//       .add_dispersion("spacecraft.mass", "lognormal", {{"sigma", 0.1}});
//   parse_campaign_toml(campaign.str(), "x.toml");  // or campaign.write_to(dir.file("c.toml"))
//
// str() writes one line per section header, [[dispersion]] header and key, in this order:
//  - a comment line;
//  - the sections in the order of the loader's list (campaign, body, orbit, spacecraft, sun, field,
//    initial, propagation, hold, basin), then any other section in the order first set; each
//    section's keys in the order first set; no blank lines;
//  - if there are any, a blank line and the [[dispersion]] tables in the order added, each with
//    target, distribution, then its parameters as given; back to back, or each after a blank line
//    with blank_line_between_tables().
// So minimal() takes lines 1-14 and a [[dispersion]] table added to it starts on line 16.
#include <filesystem>
#include <initializer_list>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace eglider::testing {

struct TomlKey;

// One TOML value, kept as the text it is written as. The C++ type picks the TOML type: an int is
// a TOML integer (14), a double a float (14.0, 1e-20), a string a quoted string; braces are an
// array ({177.453, 0, 0} is written [177.453, 0, 0], {{1, 0}, {0, 1}} [[1, 0], [0, 1]]), and so
// is a std::vector<double>, of floats. Copy a value with = or (): {value} is a one-element array.
class TomlValue {
 public:
  template <
      typename Integer,
      std::enable_if_t<std::is_integral_v<Integer> && !std::is_same_v<Integer, bool>, int> = 0>
  TomlValue(Integer value) : text_(std::to_string(value)) {}
  TomlValue(double value);
  TomlValue(bool value);
  TomlValue(const char* value);
  TomlValue(const std::string& value);
  TomlValue(std::initializer_list<TomlValue> elements);
  TomlValue(const std::vector<double>& numbers);
  // An inline table: { name = value, ... }.
  static TomlValue table(std::initializer_list<TomlKey> keys);

  const std::string& text() const { return text_; }

 private:
  struct Written {};
  TomlValue(Written, std::string text) : text_(std::move(text)) {}
  std::string text_;
};

struct TomlKey {
  std::string name;
  TomlValue value;
};
using TomlKeys = std::vector<TomlKey>;

struct DispersionTable {
  std::string target;
  std::string distribution;
  TomlKeys parameters;  // written after target and distribution, in this order
};

class CampaignToml {
 public:
  // No sections at all.
  CampaignToml() = default;
  // Only the required keys: the study's asteroid and spacecraft (Tables 1-2) at the Q = 0
  // dark-side equilibrium, propagated for a day.
  //   [body]        mu = 0.0017, radius = 14.0
  //   [spacecraft]  mass = 1.33, radius = 0.065, c_abs = 0.14, c_spec = 0.43, c_diff = 0.43
  //   [initial]     position = [177.453, 0, 0]
  //   [propagation] duration = 86400.0
  static CampaignToml minimal();

  // Sets a key: in its place when the section has it, else after the section's other keys.
  CampaignToml& set(const std::string& section, const std::string& key, const TomlValue& value);
  // Sets each key in turn; the section is written, if only as its header, even when `keys` is
  // empty.
  CampaignToml& set(const std::string& section, const TomlKeys& keys);
  // The section with exactly these keys, in this order, in the section's place.
  CampaignToml& replace_section(const std::string& section, const TomlKeys& keys);
  CampaignToml& remove(const std::string& section, const std::string& key);
  CampaignToml& remove_section(const std::string& section);

  CampaignToml& add_dispersion(const DispersionTable& table);
  CampaignToml& add_dispersion(const std::string& target, const std::string& distribution,
                               const TomlKeys& parameters = {});
  CampaignToml& add_dispersions(const std::vector<DispersionTable>& tables);
  CampaignToml& blank_line_between_tables(bool on = true);

  std::string str() const;
  // Writes str() to `path` (throws std::runtime_error when it cannot) and returns the path.
  std::string write_to(const std::filesystem::path& path) const;

 private:
  struct Section {
    std::string name;
    TomlKeys keys;
  };
  Section& section(const std::string& name);

  std::vector<Section> sections_;  // in the order first set
  std::vector<DispersionTable> dispersions_;
  bool blank_line_between_tables_ = false;
};

}  // namespace eglider::testing
