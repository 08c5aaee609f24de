#include "tests/support/campaign_fixture.h"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <system_error>

namespace eglider::testing {
namespace {

// The order of the loader's list of sections; the [[dispersion]] tables follow them all.
const char* const kSectionOrder[] = {"campaign", "body",    "orbit",       "spacecraft", "sun",
                                     "field",    "initial", "propagation", "hold",       "basin"};

std::size_t order_of(const std::string& name) {
  const auto* end = std::end(kSectionOrder);
  return static_cast<std::size_t>(std::find(std::begin(kSectionOrder), end, name) -
                                  std::begin(kSectionOrder));
}

// The shortest text that reads back as `value`, always as a TOML float: 14.0, 0.0017, 1e-20.
std::string float_text(double value) {
  char buffer[64];
  const std::to_chars_result written = std::to_chars(buffer, buffer + sizeof buffer, value);
  if (written.ec != std::errc())
    throw std::runtime_error("cannot write a double");
  std::string text(buffer, written.ptr);
  const std::size_t e = text.find('e');
  if (e != std::string::npos) {
    // 1e+06 -> 1e6, 1e-05 -> 1e-5
    std::string exponent = text.substr(e + 1);
    std::string sign;
    if (exponent[0] == '+' || exponent[0] == '-') {
      sign = exponent[0] == '-' ? "-" : "";
      exponent.erase(0, 1);
    }
    exponent.erase(0, std::min(exponent.find_first_not_of('0'), exponent.size() - 1));
    text = text.substr(0, e + 1) + sign + exponent;
  } else if (text.find_first_of(".na") == std::string::npos) {
    text += ".0";  // 86400 -> 86400.0; inf and nan stay as they are
  }
  return text;
}

std::string quoted(const std::string& value) {
  std::string text = "\"";
  for (const char c : value) {
    switch (c) {
      case '"':
        text += "\\\"";
        break;
      case '\\':
        text += "\\\\";
        break;
      case '\n':
        text += "\\n";
        break;
      case '\t':
        text += "\\t";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char escape[8];
          std::snprintf(escape, sizeof escape, "\\u%04x", static_cast<unsigned>(c));
          text += escape;
        } else {
          text += c;
        }
    }
  }
  return text + "\"";
}

template <typename Range>
std::string array_text(const Range& elements) {
  std::string text = "[";
  for (const auto& element : elements) {
    if (text.size() > 1)
      text += ", ";
    text += TomlValue(element).text();
  }
  return text + "]";
}

void write_keys(const TomlKeys& keys, std::string* text) {
  for (const TomlKey& key : keys)
    *text += key.name + " = " + key.value.text() + "\n";
}

void set_key(TomlKeys* keys, const std::string& name, const TomlValue& value) {
  const auto at = std::find_if(keys->begin(), keys->end(),
                               [&](const TomlKey& key) { return key.name == name; });
  if (at != keys->end())
    at->value = value;
  else
    keys->push_back({name, value});
}

}  // namespace

TomlValue::TomlValue(double value) : text_(float_text(value)) {}
TomlValue::TomlValue(bool value) : text_(value ? "true" : "false") {}
TomlValue::TomlValue(const char* value) : text_(quoted(value)) {}
TomlValue::TomlValue(const std::string& value) : text_(quoted(value)) {}
TomlValue::TomlValue(std::initializer_list<TomlValue> elements) : text_(array_text(elements)) {}
TomlValue::TomlValue(const std::vector<double>& numbers) : text_(array_text(numbers)) {}

TomlValue TomlValue::table(std::initializer_list<TomlKey> keys) {
  std::string text = "{";
  for (const TomlKey& key : keys)
    text += (text.size() > 1 ? ", " : " ") + key.name + " = " + key.value.text();
  return TomlValue(Written{}, text + " }");
}

CampaignToml CampaignToml::minimal() {
  CampaignToml campaign;
  campaign.set("body", {{"mu", 0.0017}, {"radius", 14.0}});
  campaign.set(
      "spacecraft",
      {{"mass", 1.33}, {"radius", 0.065}, {"c_abs", 0.14}, {"c_spec", 0.43}, {"c_diff", 0.43}});
  campaign.set("initial", "position", {177.453, 0, 0});
  campaign.set("propagation", "duration", 86400.0);
  return campaign;
}

CampaignToml::Section& CampaignToml::section(const std::string& name) {
  if (name == "dispersion")
    throw std::logic_error("[[dispersion]] tables are added with add_dispersion");
  const auto at = std::find_if(sections_.begin(), sections_.end(),
                               [&](const Section& s) { return s.name == name; });
  if (at != sections_.end())
    return *at;
  sections_.push_back({name, {}});
  return sections_.back();
}

CampaignToml& CampaignToml::set(const std::string& section_name, const std::string& key,
                                const TomlValue& value) {
  set_key(&section(section_name).keys, key, value);
  return *this;
}

CampaignToml& CampaignToml::set(const std::string& section_name, const TomlKeys& keys) {
  Section& s = section(section_name);
  for (const TomlKey& key : keys)
    set_key(&s.keys, key.name, key.value);
  return *this;
}

CampaignToml& CampaignToml::replace_section(const std::string& section_name, const TomlKeys& keys) {
  section(section_name).keys = keys;
  return *this;
}

CampaignToml& CampaignToml::remove(const std::string& section_name, const std::string& key) {
  TomlKeys& keys = section(section_name).keys;
  keys.erase(
      std::remove_if(keys.begin(), keys.end(), [&](const TomlKey& k) { return k.name == key; }),
      keys.end());
  return *this;
}

CampaignToml& CampaignToml::remove_section(const std::string& section_name) {
  sections_.erase(std::remove_if(sections_.begin(), sections_.end(),
                                 [&](const Section& s) { return s.name == section_name; }),
                  sections_.end());
  return *this;
}

CampaignToml& CampaignToml::add_dispersion(const DispersionTable& table) {
  dispersions_.push_back(table);
  return *this;
}

CampaignToml& CampaignToml::add_dispersion(const std::string& target,
                                           const std::string& distribution,
                                           const TomlKeys& parameters) {
  return add_dispersion(DispersionTable{target, distribution, parameters});
}

CampaignToml& CampaignToml::add_dispersions(const std::vector<DispersionTable>& tables) {
  for (const DispersionTable& table : tables)
    add_dispersion(table);
  return *this;
}

CampaignToml& CampaignToml::blank_line_between_tables(bool on) {
  blank_line_between_tables_ = on;
  return *this;
}

std::string CampaignToml::str() const {
  std::vector<const Section*> ordered;
  for (const Section& s : sections_)
    ordered.push_back(&s);
  std::stable_sort(ordered.begin(), ordered.end(), [](const Section* a, const Section* b) {
    return order_of(a->name) < order_of(b->name);
  });

  std::string text = "# test campaign\n";
  for (const Section* s : ordered) {
    text += "[" + s->name + "]\n";
    write_keys(s->keys, &text);
  }
  for (std::size_t i = 0; i < dispersions_.size(); ++i) {
    if (i == 0 || blank_line_between_tables_)
      text += "\n";
    const DispersionTable& table = dispersions_[i];
    text += "[[dispersion]]\n";
    write_keys({{"target", table.target}, {"distribution", table.distribution}}, &text);
    write_keys(table.parameters, &text);
  }
  return text;
}

std::string CampaignToml::write_to(const std::filesystem::path& path) const {
  std::ofstream out(path);
  out << str();
  if (!out.flush())
    throw std::runtime_error("cannot write campaign file " + path.string());
  return path.string();
}

}  // namespace eglider::testing
